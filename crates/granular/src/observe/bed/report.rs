//! The box observer's results: the report with error bars (`BoxReport`), its scalar summary (`BoxSummary`,
//! summary.json's `observables.box`), and the CSV files it writes and reads back.

use super::*;

use super::tables::{read_columns, table};

/// What the observer found, with error bars: the scalars of summary.json and the curves of the CSV files beside it.
#[derive(Clone, Debug, Serialize)]
pub struct BoxReport {
    /// The scalar results (summary.json's `observables.box`).
    pub summary: BoxSummary,
    /// Column bin width.
    pub bin: f64,
    /// Ñ(x).
    pub columns: ColumnTable,
    /// g(r) per region.
    pub pair: PairTable,
    /// f(u) per region.
    pub velocity: VelocityTable,
    /// Density and temperature against height.
    pub profiles: ProfileTable,
    /// The FFT spectrum.
    pub spectrum: SpectrumTable,
    /// The net horizontal flux per column, below and above the split.
    pub flux: FluxTable,
    /// The Welch spectrum.
    pub welch: WelchTable,
    /// Welch power per frequency (the first 128 bins, rows) and column (entries): the paper's Fig. 5.
    pub welch_map: Vec<Vec<f64>>,
    /// The per-sample record (`series.csv`'s rows).
    pub series: Vec<SeriesRow>,
    /// The static structure factor of the column counts, q ≤ [`STRUCTURE_Q_MAX`] ([`cosine_structure_factor`]).
    pub structure_factor: StructureFactor,
    /// Rough discs: the rotational temperature profile (`spin_profiles.csv`); `None` for smooth discs.
    pub spin_profiles: Option<SpinProfileTable>,
    /// T_xx and T_yy against height (`temperature_components.csv`); `None` when read from a run written before
    /// the table existed.
    pub components: Option<ComponentProfileTable>,
}

csv_row! {
    /// One sample of the box observer's per-sample record: a row of `series.csv`.
    SeriesRow {
        /// Time of the sample.
        time,
        /// The order parameter (rms of the first cosine modes of Ñ(x)).
        order_parameter,
        /// Number of dense regions.
        dense_regions,
        /// Their mean width (NaN without one).
        region_width,
        /// Mean Ñ in the dense columns.
        dense_level,
        /// Mean Ñ in the dilute columns.
        dilute_level,
        /// Position of the interface (NaN unless one dense and one dilute side).
        interface,
        /// First cosine mode c₁ of Ñ(x) (positive: denser on the left).
        first_mode,
        /// ⟨v_x²⟩ over every disc.
        horizontal_temperature,
    }
}

impl BoxObserver {
    /// Ñ per column over the kept samples: the mean and its standard error over blocks.
    fn column_profile(&self, keep: &[usize]) -> (Vec<f64>, Vec<f64>) {
        (0..self.bins)
            .map(|j| {
                let series: Vec<f64> = keep.iter().map(|&k| self.spacetime[k][j] as f64).collect();
                let e = block_average(&series);
                (e.mean, e.stderr)
            })
            .unzip()
    }

    /// Impacts per unit time on each side wall between kept samples (None without side walls or samples).
    fn wall_flux(&self, keep: &[usize]) -> Option<Estimate> {
        let rates: Vec<f64> = keep
            .windows(2)
            .map(|w| {
                let (a, b) = (self.wall_hits[w[0]], self.wall_hits[w[1]]);
                (b.1 - a.1) as f64 / ((b.0 - a.0) * self.side_walls.len().max(1) as f64)
            })
            .collect();
        (!self.side_walls.is_empty() && rates.len() >= 2).then(|| block_average(&rates))
    }

    /// Every sample's row of `series.csv`.
    fn series_rows(&self) -> Vec<SeriesRow> {
        self.samples.iter().map(|s| s.row).collect()
    }

    /// Averages from samples at or after `from` (time).
    pub fn report(&self, from: f64) -> BoxReport {
        let keep: Vec<usize> = (0..self.samples.len()).filter(|&k| self.samples[k].row.time >= from).collect();
        let blocks: Vec<&Histograms> = self.blocks.iter().filter(|b| b.start >= from && b.samples > 0).collect();
        let bw = self.width / self.bins as f64;
        let x: Vec<f64> = (0..self.bins).map(|j| (j as f64 + 0.5) * bw).collect();
        let (scaled_density, stderr) = self.column_profile(&keep);
        let c = Curves::over(&blocks, self.width, self.bins);
        let (frequencies, power, dominant_frequency, dominant_x) = self.spectrum(&keep);
        let (welch_omega, welch_power, welch_stderr, welch_segments, welch_map) = self.welch(&keep);
        let profiles: Vec<&[f32]> = keep.iter().filter_map(|&k| self.spacetime.get(k).map(Vec::as_slice)).collect();
        let structure_factor =
            cosine_structure_factor(&profiles, self.per_width * self.width, self.width, STRUCTURE_Q_MAX);
        let summary = self.summary(&keep, &blocks, &c, (dominant_frequency, dominant_x), &structure_factor);
        let Curves {
            g: [(g_dense, g_dense_stderr), (g_dilute, g_dilute_stderr)],
            f: [(f_dense, f_dense_stderr), (f_dilute, f_dilute_stderr)],
            density: (density, density_stderr),
            temperature: (temperature, temperature_stderr),
            spin,
            flux: [(flux_low, flux_low_stderr), (flux_high, flux_high_stderr)],
            components: [(xx, xx_err), (yy, yy_err)],
        } = c;
        let heights: Vec<f64> = (0..HEIGHT_BINS).map(|b| (b as f64 + 0.5) * HEIGHT_BIN).collect();
        let spin_profiles = spin.map(|[(t, t_err), (r, r_err)]| SpinProfileTable {
            height: heights.clone(),
            rotational_temperature: t,
            rotational_temperature_stderr: t_err,
            ratio: r,
            ratio_stderr: r_err,
        });
        BoxReport {
            summary,
            bin: bw,
            columns: ColumnTable { x: x.clone(), scaled_density, stderr },
            pair: PairTable {
                r: (0..GR_BINS).map(|b| (b as f64 + 0.5) * GR_BIN).collect(),
                g_dense,
                g_dense_stderr,
                g_dilute,
                g_dilute_stderr,
            },
            velocity: VelocityTable {
                u: (0..VEL_BINS).map(|b| -VEL_RANGE + (b as f64 + 0.5) * VEL_BIN).collect(),
                f_dense,
                f_dense_stderr,
                f_dilute,
                f_dilute_stderr,
            },
            profiles: ProfileTable {
                height: (0..HEIGHT_BINS).map(|b| (b as f64 + 0.5) * HEIGHT_BIN).collect(),
                density,
                density_stderr,
                temperature,
                temperature_stderr,
            },
            spectrum: SpectrumTable { omega: frequencies, power },
            flux: FluxTable { x, flux_low, flux_low_stderr, flux_high, flux_high_stderr },
            welch: WelchTable {
                segments: vec![welch_segments as f64; welch_omega.len()],
                omega: welch_omega,
                power: welch_power,
                stderr: welch_stderr,
            },
            welch_map,
            series: self.series_rows(),
            structure_factor,
            spin_profiles,
            components: Some(ComponentProfileTable {
                height: heights.clone(),
                temperature_xx: xx,
                temperature_xx_stderr: xx_err,
                temperature_yy: yy,
                temperature_yy_stderr: yy_err,
            }),
        }
    }

    /// The scalar results over the kept samples and blocks.
    fn summary(
        &self,
        keep: &[usize],
        blocks: &[&Histograms],
        c: &Curves,
        (dominant_frequency, dominant_x): (f64, f64),
        structure_factor: &StructureFactor,
    ) -> BoxSummary {
        let pick = |f: fn(&BedSample) -> f64| keep.iter().map(|&k| f(&self.samples[k])).collect::<Vec<f64>>();
        let finite = |v: Vec<f64>| {
            let f: Vec<f64> = v.into_iter().filter(|x| x.is_finite()).collect();
            (f.len() >= 2).then(|| block_average(&f))
        };
        // First bin at or beyond contact, r ∈ [1, 1.2).
        let contact_bin = (1.0 / GR_BIN).round() as usize;
        let contact = |(g, e): &(Vec<f64>, Vec<f64>)| Estimate {
            mean: g.get(contact_bin).copied().unwrap_or(f64::NAN),
            stderr: e.get(contact_bin).copied().unwrap_or(f64::NAN),
            tau_int: 0.5 * BLOCK as f64,
            samples: self.blocks.len(),
        };
        let strip_fraction = |k: usize| {
            let (count, area) = blocks.iter().fold((0.0, 0.0), |(c, a), b| (c + b.strip_count[k], a + b.strip_area[k]));
            if area > 0.0 { std::f64::consts::FRAC_PI_4 * count / area } else { f64::NAN }
        };
        let with_region: Vec<f64> = pick(|s| s.row.dense_regions).iter().map(|&r| f64::from(r >= 1.0)).collect();
        BoxSummary {
            samples: keep.len(),
            order_parameter: block_average(&pick(|s| s.row.order_parameter)),
            order_parameter_uniform: (2.0 * MODES as f64 / (self.per_width * self.width)).sqrt(),
            dense_level: finite(pick(|s| s.row.dense_level)),
            dilute_level: finite(pick(|s| s.row.dilute_level)),
            dense_fraction: block_average(&pick(|s| s.dense_fraction)),
            kurtosis_dense: (self.kurtosis[0].len() >= 2).then(|| block_average(&self.kurtosis[0])),
            kurtosis_dilute: (self.kurtosis[1].len() >= 2).then(|| block_average(&self.kurtosis[1])),
            g_contact_dense: contact(&c.g[0]),
            g_contact_dilute: contact(&c.g[1]),
            side_wall_flux: self.wall_flux(keep),
            dominant_frequency,
            dominant_x,
            separated_fraction: block_average(&with_region),
            regions: block_average(&pick(|s| s.row.dense_regions)),
            region_width: finite(pick(|s| s.row.region_width)),
            interface: finite(pick(|s| s.row.interface)),
            horizontal_temperature: block_average(&pick(|s| s.row.horizontal_temperature)),
            strip_area_fraction_dense: strip_fraction(0),
            strip_area_fraction_dilute: strip_fraction(1),
            structure_factor_low: low_q_mean(structure_factor),
            ornstein_zernike: ornstein_zernike(structure_factor, STRUCTURE_Q_FIT),
        }
    }
}

/// A curve and its standard error per bin.
type Curve = (Vec<f64>, Vec<f64>);

/// The histogram curves of the kept blocks, each the mean over blocks with its standard error; index 0 is the
/// dense region (or the low band), 1 the dilute (or the high band).
struct Curves {
    /// g(r).
    g: [Curve; 2],
    /// f(u).
    f: [Curve; 2],
    /// Number density against height.
    density: Curve,
    /// Temperature against height.
    temperature: Curve,
    /// Rough discs: rotational temperature and T_rot/T against height.
    spin: Option<[Curve; 2]>,
    /// T_xx and T_yy against height, over the blocks that carry Σ v_x².
    components: [Curve; 2],
    /// Net horizontal flux per column, below and above the split.
    flux: [Curve; 2],
}

impl Curves {
    fn over(blocks: &[&Histograms], width: f64, bins: usize) -> Curves {
        let curves =
            |f: &dyn Fn(&Histograms) -> Vec<f64>| over_blocks(&blocks.iter().map(|b| f(b)).collect::<Vec<_>>());
        let g = |k: usize| {
            curves(&|b: &Histograms| {
                b.gr_counts[k].iter().zip(&b.gr_norm[k]).map(|(c, n)| if *n > 0.0 { c / n } else { f64::NAN }).collect()
            })
        };
        let f = |k: usize| {
            curves(&|b: &Histograms| {
                let total: f64 = b.velocity[k].iter().sum();
                b.velocity[k].iter().map(|c| if total > 0.0 { c / (total * VEL_BIN) } else { f64::NAN }).collect()
            })
        };
        let flux = |band: usize| {
            curves(&|b: &Histograms| {
                if b.flux[band].is_empty() {
                    vec![f64::NAN; bins]
                } else {
                    b.flux[band].iter().map(|f| f / b.samples as f64).collect()
                }
            })
        };
        Curves {
            g: [g(0), g(1)],
            f: [f(0), f(1)],
            density: curves(&|b: &Histograms| {
                b.height_count.iter().map(|c| c / (b.samples as f64 * width * HEIGHT_BIN)).collect()
            }),
            temperature: curves(&|b: &Histograms| {
                b.height_count.iter().zip(&b.height_v2).map(|(c, e)| if *c > 0.0 { e / c } else { f64::NAN }).collect()
            }),
            spin: blocks.iter().any(|b| !b.height_spin.is_empty()).then(|| {
                let per_disc = |b: &Histograms, k: usize| {
                    let c = b.height_count[k];
                    if c > 0.0 && !b.height_spin.is_empty() { b.height_spin[k] / c } else { f64::NAN }
                };
                [
                    curves(&|b: &Histograms| (0..HEIGHT_BINS).map(|k| per_disc(b, k)).collect()),
                    curves(&|b: &Histograms| {
                        (0..HEIGHT_BINS).map(|k| per_disc(b, k) / (b.height_v2[k] / b.height_count[k])).collect()
                    }),
                ]
            }),
            flux: [flux(0), flux(1)],
            components: [false, true].map(|yy| {
                // A block without Σ v_x² (resumed from an earlier checkpoint) gives NaN, which over_blocks skips.
                curves(&|b: &Histograms| {
                    (0..HEIGHT_BINS)
                        .map(|k| match (b.height_vx2.get(k), b.height_vx2.get(HEIGHT_BINS + k)) {
                            (Some(&xx), _) if b.height_count[k] > 0.0 && !yy => xx / b.height_count[k],
                            // Discs: the vertical component from the total (the published path, kept to the bit).
                            (Some(&xx), _) if b.height_count[k] > 0.0 && DIM == 2 => {
                                (2.0 * b.height_v2[k] - xx) / b.height_count[k]
                            }
                            (_, Some(&zz)) if b.height_count[k] > 0.0 => zz / b.height_count[k],
                            _ => f64::NAN,
                        })
                        .collect()
                })
            }),
        }
    }
}

/// The mean of S(q) over q ≤ [`STRUCTURE_Q_LOW`] with its standard error (None when no q is that low).
fn low_q_mean(structure_factor: &StructureFactor) -> Option<Estimate> {
    let low: Vec<(f64, f64)> = structure_factor
        .q
        .iter()
        .zip(structure_factor.s.iter().zip(&structure_factor.stderr))
        .filter(|(q, _)| **q <= STRUCTURE_Q_LOW)
        .map(|(_, (s, e))| (*s, *e))
        .collect();
    (!low.is_empty()).then(|| Estimate {
        mean: low.iter().map(|l| l.0).sum::<f64>() / low.len() as f64,
        stderr: low.iter().map(|l| l.1 * l.1).sum::<f64>().sqrt() / low.len() as f64,
        tau_int: f64::NAN,
        samples: low.len(),
    })
}

/// The scalar results of the box observer: summary.json's `observables.box`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BoxSummary {
    /// Samples after equilibration that the averages use.
    pub samples: usize,
    /// Order parameter of the cosine modes of Ñ(x).
    pub order_parameter: Estimate,
    /// √(6/N): its value for uniformly random columns.
    #[serde(deserialize_with = "nan_if_null")]
    pub order_parameter_uniform: f64,
    /// Mean Ñ of the dense columns.
    pub dense_level: Option<Estimate>,
    /// Mean Ñ of the dilute columns.
    pub dilute_level: Option<Estimate>,
    /// Fraction of columns that are dense.
    pub dense_fraction: Estimate,
    /// Kurtosis of u_x in the dense columns.
    pub kurtosis_dense: Option<Estimate>,
    /// Kurtosis of u_x in the dilute columns.
    pub kurtosis_dilute: Option<Estimate>,
    /// g at contact in the dense columns.
    pub g_contact_dense: Estimate,
    /// g at contact in the dilute columns.
    pub g_contact_dilute: Estimate,
    /// Collisions per unit time with each side wall.
    pub side_wall_flux: Option<Estimate>,
    /// Radian frequency of the largest power of Ñ(x, t).
    #[serde(deserialize_with = "nan_if_null")]
    pub dominant_frequency: f64,
    /// Column where that frequency's power peaks.
    #[serde(deserialize_with = "nan_if_null")]
    pub dominant_x: f64,
    /// Fraction of samples with at least one dense region (the module's definition).
    pub separated_fraction: Estimate,
    /// Dense regions per sample.
    pub regions: Estimate,
    /// Mean width (σ) of the dense regions, over samples that have one.
    pub region_width: Option<Estimate>,
    /// Interface position (σ) over samples that have one; its `tau_int` (in samples) is the autocorrelation time.
    pub interface: Option<Estimate>,
    /// ⟨v_x²⟩ over all discs.
    pub horizontal_temperature: Estimate,
    /// Area fraction of the g(r) strip (y < 4σ above the base) in the dense columns.
    #[serde(deserialize_with = "nan_if_null")]
    pub strip_area_fraction_dense: f64,
    /// The same in the dilute columns.
    #[serde(deserialize_with = "nan_if_null")]
    pub strip_area_fraction_dilute: f64,
    /// Mean S(q) of the column counts over the modes with q ≤ [`STRUCTURE_Q_LOW`] (1 for independent columns; it
    /// does not depend on W for a uniform bed and grows with W for a separated one); its error from the modes'.
    #[serde(default)]
    pub structure_factor_low: Option<Estimate>,
    /// The Ornstein–Zernike fit B + A/(1 + ξ²q²) of S(q) over q ≤ [`STRUCTURE_Q_FIT`]: the lateral correlation length
    /// ξ of the bed's density fluctuations.
    #[serde(default)]
    pub ornstein_zernike: Option<OrnsteinZernike>,
}

impl SummaryEntry for BoxSummary {
    const KEY: &'static str = "box";
}

impl BoxReport {
    /// Profiles, distributions and spectra as CSV files (name, contents) beside summary.json.
    pub fn files(&self) -> Vec<(String, String)> {
        let sq = &self.structure_factor;
        let header = SeriesRow::header();
        let mut series: Vec<Vec<f64>> = vec![Vec::with_capacity(self.series.len()); header.split(',').count()];
        for row in &self.series {
            for (column, v) in series.iter_mut().zip(row.values()) {
                column.push(v);
            }
        }
        let series: Vec<&[f64]> = series.iter().map(Vec::as_slice).collect();
        vec![
            self.columns.file(),
            self.pair.file(),
            self.velocity.file(),
            self.profiles.file(),
            self.spectrum.file(),
            self.flux.file(),
            self.welch.file(),
            (WELCH_MAP_FILE.into(), self.welch_map_csv()),
            (STRUCTURE_FILE.into(), table(STRUCTURE_HEADER, &[&sq.q, &sq.s, &sq.stderr])),
            (SERIES_FILE.into(), table(&header, &series)),
        ]
        .into_iter()
        .chain(self.spin_profiles.as_ref().map(SpinProfileTable::file))
        .chain(self.components.as_ref().map(ComponentProfileTable::file))
        .collect()
    }

    /// `welch_map.csv`: the frequency, then the Welch power of each column.
    fn welch_map_csv(&self) -> String {
        let mut cols: Vec<Vec<f64>> = vec![self.welch.omega.iter().take(self.welch_map.len()).copied().collect()];
        for j in 0..self.columns.x.len() {
            cols.push(self.welch_map.iter().map(|row| row.get(j).copied().unwrap_or(f64::NAN)).collect());
        }
        let refs: Vec<&[f64]> = cols.iter().map(Vec::as_slice).collect();
        table(&map_header(&self.columns.x), &refs)
    }

    /// Read a finished run's report back from its folder: the scalars from `summary.json` (through the typed
    /// summary) and the curves from the CSV files [`BoxReport::files`] wrote. Every number comes back bit for bit
    /// (the files hold shortest round-trip decimals).
    pub fn read(dir: &Path, summary: &BoxSummary) -> Result<BoxReport, ReadError> {
        let columns = ColumnTable::read(dir)?;
        let map = read_columns(&dir.join(WELCH_MAP_FILE), &map_header(&columns.x))?;
        let welch_map: Vec<Vec<f64>> = (0..map[0].len()).map(|k| map[1..].iter().map(|c| c[k]).collect()).collect();
        let series = read_columns(&dir.join(SERIES_FILE), &SeriesRow::header())?;
        let series: Vec<SeriesRow> = (0..series[0].len())
            .map(|k| SeriesRow::from_values(&series.iter().map(|c| c[k]).collect::<Vec<_>>()))
            .collect();
        // Runs written before the structure factor was kept have no file for it.
        let structure_factor = if dir.join(STRUCTURE_FILE).exists() {
            let mut sq = read_columns(&dir.join(STRUCTURE_FILE), STRUCTURE_HEADER)?.into_iter();
            let mut next = || sq.next().unwrap_or_default();
            StructureFactor { q: next(), s: next(), stderr: next() }
        } else {
            StructureFactor { q: vec![], s: vec![], stderr: vec![] }
        };
        Ok(BoxReport {
            summary: *summary,
            // Bin centres are (j + ½) × bin.
            bin: columns.x.first().map_or(f64::NAN, |x0| 2.0 * x0),
            columns,
            pair: PairTable::read(dir)?,
            velocity: VelocityTable::read(dir)?,
            profiles: ProfileTable::read(dir)?,
            spectrum: SpectrumTable::read(dir)?,
            flux: FluxTable::read(dir)?,
            welch: WelchTable::read(dir)?,
            welch_map,
            series,
            structure_factor,
            spin_profiles: if dir.join(SpinProfileTable::FILE).exists() {
                Some(SpinProfileTable::read(dir)?)
            } else {
                None
            },
            components: if dir.join(ComponentProfileTable::FILE).exists() {
                Some(ComponentProfileTable::read(dir)?)
            } else {
                None
            },
        })
    }
}

const WELCH_MAP_FILE: &str = "welch_map.csv";
const STRUCTURE_FILE: &str = "structure_factor.csv";
const SERIES_FILE: &str = "series.csv";

/// Header of `welch_map.csv`: the frequency, then one column per column centre x.
fn map_header(x: &[f64]) -> String {
    let mut h = String::from("omega");
    for x in x {
        let _ = write!(h, ",x{x}");
    }
    h
}
const STRUCTURE_HEADER: &str = "q,structure_factor,stderr";

#[cfg(test)]
mod read_back_tests {
    use super::*;
    use crate::types::SimRng;
    use rand::{RngExt, SeedableRng};

    #[test]
    fn a_report_read_back_from_its_files_equals_the_one_in_memory() {
        // A synthetic bed: columns filled with a dense left half and a dilute right half, drifting velocities.
        let mut obs = BoxObserver::new(100.0, 400, 0.0, vec![]);
        let mut s = SimRng::seed_from_u64(7);
        let mut u = || s.random::<f64>();
        let regions = vec![Region::Dense; obs.bins];
        for k in 0..300 {
            let states: Vec<([f64; 2], [f64; 2])> = (0..400)
                .map(|i| {
                    let x = if i < 300 { 50.0 * u() } else { 50.0 + 50.0 * u() };
                    ([x, 3.0 * u()], [u() - 0.5, u() - 0.5])
                })
                .collect();
            let n_tilde = obs.scaled_columns(states.iter().map(|s| s.0[0]));
            obs.samples.push(BedSample {
                row: SeriesRow {
                    time: k as f64,
                    order_parameter: BoxObserver::order_of(&n_tilde),
                    dense_regions: f64::NAN,
                    region_width: f64::NAN,
                    dense_level: n_tilde[..obs.bins / 2].iter().sum::<f64>() / (obs.bins / 2) as f64,
                    dilute_level: n_tilde[obs.bins / 2..].iter().sum::<f64>() / (obs.bins / 2) as f64,
                    interface: f64::NAN,
                    first_mode: f64::NAN,
                    horizontal_temperature: f64::NAN,
                },
                dense_fraction: 0.5,
            });
            obs.spacetime.push(n_tilde.iter().map(|&v| v as f32).collect());
            obs.wall_hits.push((k as f64, 3 * k));
            obs.side_walls = vec![0];
            obs.accumulate_gr(&states, &regions);
            let u: Vec<f64> = states.iter().map(|s| s.1[0]).collect();
            let block = obs.blocks.last_mut().expect("accumulate_gr opens a block");
            block.samples += 1;
            for k in 0..2 {
                if let Some(kurt) = block.add_velocities(k, &u) {
                    obs.kurtosis[k].push(kurt);
                }
            }
        }
        let report = obs.report(0.0);
        // Every kind of curve has data.
        for curve in [
            &report.columns.scaled_density,
            &report.pair.g_dense,
            &report.velocity.f_dense,
            &report.profiles.density,
            &report.spectrum.power,
        ] {
            assert!(curve.iter().filter(|v| v.is_finite()).count() > 3, "{curve:?}");
        }
        assert!(report.summary.side_wall_flux.is_some() && report.summary.order_parameter.mean > 0.1);
        let dir = std::env::temp_dir().join(format!("granular-bed-read-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for (name, text) in report.files() {
            std::fs::write(dir.join(name), text).unwrap();
        }
        // Through JSON, as summary.json holds it.
        let json = serde_json::to_string(&report.summary).unwrap();
        let summary: BoxSummary = serde_json::from_str(&json).unwrap();
        let back = BoxReport::read(&dir, &summary).unwrap();
        assert_eq!(back.files(), report.files());
        assert_eq!(serde_json::to_string(&back.summary).unwrap(), json);
        assert_eq!(back.bin.to_bits(), report.bin.to_bits());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
