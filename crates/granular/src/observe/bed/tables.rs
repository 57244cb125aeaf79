//! The box report's CSV files as typed tables, each declared once with [`csv_table!`]: its fields are the file's
//! columns in order and its header their names, so one declaration writes the file and reads it back.

use super::*;

/// A CSV file of equal-length columns beside summary.json, declared once: the struct's fields are the file's
/// columns in order, and the header is their names.
macro_rules! csv_table {
    ($(#[$meta:meta])* $name:ident = $file:literal { $($(#[$fmeta:meta])* $field:ident),+ $(,)? }) => {
        $(#[$meta])*
        #[derive(Clone, Debug, Default, PartialEq, Serialize)]
        pub struct $name {
            $($(#[$fmeta])* pub $field: Vec<f64>,)+
        }

        impl $name {
            /// The file's name.
            pub const FILE: &'static str = $file;

            /// The header: the field names in order.
            pub fn header() -> String {
                [$(stringify!($field)),+].join(",")
            }

            /// The file's name and text (shortest round-trip decimals; a short column is padded with NaN).
            pub fn file(&self) -> (String, String) {
                (Self::FILE.into(), table(&Self::header(), &[$(self.$field.as_slice()),+]))
            }

            /// The table read back from the run's folder, every number bit for bit.
            pub fn read(dir: &Path) -> Result<Self, ReadError> {
                let mut cols = read_columns(&dir.join(Self::FILE), &Self::header())?.into_iter();
                Ok(Self { $($field: cols.next().unwrap_or_default(),)+ })
            }
        }
    };
}

/// A struct of numbers that is one row of a CSV file, declared once: its fields are the columns in order, and the
/// header is their names.
macro_rules! csv_row {
    ($(#[$meta:meta])* $name:ident { $($(#[$fmeta:meta])* $field:ident),+ $(,)? }) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Serialize)]
        pub struct $name {
            $($(#[$fmeta])* pub $field: f64,)+
        }

        impl $name {
            /// The header: the field names in order.
            pub fn header() -> String {
                [$(stringify!($field)),+].join(",")
            }

            /// The fields in the header's order.
            pub fn values(&self) -> Vec<f64> {
                vec![$(self.$field),+]
            }

            /// The row of `values` in the header's order (NaN for any missing).
            pub fn from_values(values: &[f64]) -> Self {
                let mut v = values.iter().copied();
                Self { $($field: v.next().unwrap_or(f64::NAN),)+ }
            }
        }
    };
}

csv_table! {
    /// Time-averaged Ñ(x) per column bin.
    ColumnTable = "columns.csv" {
        /// Bin centres.
        x,
        /// Ñ.
        scaled_density,
        /// Its standard error (block averages).
        stderr,
    }
}

csv_table! {
    /// g(r) in the strip y < 4σ above the base, per region (reference: the same strip at the previous g(r) sample).
    PairTable = "pair_distribution.csv" {
        /// Bin centres r.
        r,
        /// g(r) in the dense columns.
        g_dense,
        /// Its standard error.
        g_dense_stderr,
        /// g(r) in the dilute columns.
        g_dilute,
        /// Its standard error.
        g_dilute_stderr,
    }
}

csv_table! {
    /// f(u) of u = u_x/√⟨u_x²⟩ per region.
    VelocityTable = "velocity_distribution.csv" {
        /// Bin centres u.
        u,
        /// f(u) in the dense columns.
        f_dense,
        /// Its standard error.
        f_dense_stderr,
        /// f(u) in the dilute columns.
        f_dilute,
        /// Its standard error.
        f_dilute_stderr,
    }
}

csv_table! {
    /// Number density and temperature against height, each with its standard error over blocks of 200 samples.
    ProfileTable = "profiles.csv" {
        /// Bin centres, height above the base's mean plane.
        height,
        /// Number density.
        density,
        /// Its standard error.
        density_stderr,
        /// Temperature.
        temperature,
        /// Its standard error.
        temperature_stderr,
    }
}

csv_table! {
    /// Rough discs: rotational temperature and its ratio to the translational one against height, each with its
    /// standard error over blocks of 200 samples.
    SpinProfileTable = "spin_profiles.csv" {
        /// Bin centres, height above the base's mean plane.
        height,
        /// Rotational temperature I⟨ω²⟩.
        rotational_temperature,
        /// Its standard error.
        rotational_temperature_stderr,
        /// T_rot/T, block by block.
        ratio,
        /// Its standard error.
        ratio_stderr,
    }
}

csv_table! {
    /// The kinetic temperature's components against height, T_xx = ⟨v_x²⟩ and T_yy = ⟨v_y²⟩ (the temperature of
    /// `profiles.csv` is their mean; for spheres T_yy is the vertical ⟨v_z²⟩ and the mean has the depth's too),
    /// each with its standard error over blocks of 200 samples. A run resumed from a checkpoint written before
    /// this table existed leaves the block it resumed in out.
    ComponentProfileTable = "temperature_components.csv" {
        /// Bin centres, height above the base's mean plane.
        height,
        /// ⟨v_x²⟩.
        temperature_xx,
        /// Its standard error.
        temperature_xx_stderr,
        /// ⟨v_y²⟩ for discs; for spheres the vertical ⟨v_z²⟩ (the column keeps its name: the vertical component).
        temperature_yy,
        /// Its standard error.
        temperature_yy_stderr,
    }
}

csv_table! {
    /// Temporal spectrum of Ñ(x, t), power summed over x.
    SpectrumTable = "spectrum.csv" {
        /// Radian frequencies.
        omega,
        /// Power.
        power,
    }
}

csv_table! {
    /// Net horizontal particle flux across the vertical line at each column centre (discs per unit time), below
    /// and above the height split, with standard errors over blocks.
    FluxTable = "flux.csv" {
        /// Column centres.
        x,
        /// Below the split.
        flux_low,
        /// Its standard error.
        flux_low_stderr,
        /// Above the split.
        flux_high,
        /// Its standard error.
        flux_high_stderr,
    }
}

csv_table! {
    /// Welch spectrum of Ñ(x, t) summed over x: mean power over segments and its standard error.
    WelchTable = "welch.csv" {
        /// Radian frequencies.
        omega,
        /// Mean power.
        power,
        /// Its standard error over segments.
        stderr,
        /// Segments averaged (the same in every row).
        segments,
    }
}

impl WelchTable {
    /// Segments averaged.
    pub fn segment_count(&self) -> usize {
        self.segments.first().map_or(0, |&m| m as usize)
    }
}

/// The columns of a CSV that `table` wrote, after checking its header.
pub(super) fn read_columns(path: &Path, header: &str) -> Result<Vec<Vec<f64>>, ReadError> {
    let text = ReadError::read_to_string(path)?;
    let mut lines = text.lines();
    if lines.next() != Some(header) {
        return Err(ReadError::format(path, format!("expected the header {header}")));
    }
    let mut cols = vec![vec![]; header.split(',').count()];
    for line in lines {
        for (c, v) in cols.iter_mut().zip(line.split(',')) {
            c.push(v.parse::<f64>().map_err(|e| ReadError::format(path, format!("{v}: {e}")))?);
        }
    }
    Ok(cols)
}

/// A CSV of `header` and the columns `cols` side by side; a column without data (no samples after
/// `run.equilibrate`) is NaN, not missing.
pub(super) fn table(header: &str, cols: &[&[f64]]) -> String {
    let mut s = format!("{header}\n");
    for k in 0..cols.iter().map(|c| c.len()).max().unwrap_or(0) {
        let row: Vec<String> = cols.iter().map(|c| c.get(k).copied().unwrap_or(f64::NAN).to_string()).collect();
        s.push_str(&row.join(","));
        s.push('\n');
    }
    s
}
