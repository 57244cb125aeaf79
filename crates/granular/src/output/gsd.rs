//! GSD trajectories (HOOMD-blue's format, read by gsd, freud, OVITO, MDAnalysis): the file layer written from its
//! specification (GSD 2.1: a 256-byte header, an index of 32-byte chunk entries, a list of chunk names, the data)
//! and the `hoomd` schema 1.4's chunks for a frame of discs. No Rust crate writes GSD, so this one does.
//!
//! A frame is appended in two writes: its data at the end of the file, then its index entries into the index
//! block. A process killed between them leaves a file whose index ends at the frame before: every frame written
//! before the last one opens. When the index block is full a twice-larger copy is written at the end of the file
//! before the header points at it, so the file is readable at every instant.
//!
//! Layout of a 2D frame (as HOOMD writes 2D): `configuration/dimensions` = 2, `configuration/box` =
//! (L_x, L_y, 0, 0, 0, 0), positions (x, y, 0) relative to the box centre (HOOMD's box is centred on the origin; a
//! scene's box starts at `domain.origin`), velocities (v_x, v_y, 0), single precision. The attributes (`types`,
//! `typeid`, `mass`, `diameter`, and for rough discs `moment_inertia` = (0, 0, I)) are written in frame 0 only,
//! which the schema makes every frame's; rough discs' `angmom` is HOOMD's quaternion (0, 0, 0, 2Iω) for the
//! identity orientation. Under `log/`: `time`, `pair_collisions`, `kinetic_energy`, `potential_energy`.

use crate::types::math::{DIM, Spin, Vector, ZERO};
use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, SeekFrom, Write};
use std::os::unix::fs::FileExt;
use std::path::Path;

const MAGIC: u64 = 0x65DF_65DF_65DF_65DF;
const HEADER: u64 = 256;
const ENTRY: u64 = 32;
const NAME_BLOCK: u64 = 64;
/// GSD file layer 2.1 and `hoomd` schema 1.4, as (major << 16) | minor.
const GSD_VERSION: u32 = (2 << 16) | 1;
const SCHEMA_VERSION: u32 = (1 << 16) | 4;
/// Index entries a new file holds before its index is moved and doubled.
const INITIAL_ENTRIES: u64 = 256;

/// A chunk's element type (GSD's type ids).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// uint8
    U8 = 1,
    /// uint32
    U32 = 3,
    /// uint64
    U64 = 4,
    /// int8 (type names)
    I8 = 5,
    /// float (32-bit)
    F32 = 9,
    /// double
    F64 = 10,
}

impl Kind {
    fn size(self) -> u64 {
        match self {
            Kind::U8 | Kind::I8 => 1,
            Kind::U32 | Kind::F32 => 4,
            Kind::U64 | Kind::F64 => 8,
        }
    }

    fn from_id(id: u8) -> Option<Kind> {
        [Kind::U8, Kind::U32, Kind::U64, Kind::I8, Kind::F32, Kind::F64].into_iter().find(|k| *k as u8 == id)
    }
}

/// One data chunk: `n` rows of `m` elements of `kind`, little-endian bytes.
#[derive(Clone, Debug, PartialEq)]
pub struct Chunk {
    /// Its name (`particles/position`).
    pub name: String,
    /// Element type.
    pub kind: Kind,
    /// Rows.
    pub n: u64,
    /// Columns.
    pub m: u32,
    /// The data, row after row.
    pub bytes: Vec<u8>,
}

impl Chunk {
    /// A chunk of f32 rows of width `m`.
    pub fn f32(name: &str, m: u32, values: impl IntoIterator<Item = f32>) -> Chunk {
        let bytes: Vec<u8> = values.into_iter().flat_map(f32::to_le_bytes).collect();
        Chunk { name: name.into(), kind: Kind::F32, n: bytes.len() as u64 / (4 * m as u64), m, bytes }
    }
    /// A 1 × 1 chunk of one value's little-endian bytes.
    fn scalar(name: &str, kind: Kind, bytes: Vec<u8>) -> Chunk {
        Chunk { name: name.into(), kind, n: 1, m: 1, bytes }
    }
    /// Its values as f64, whatever its numeric type.
    pub fn values(&self) -> Vec<f64> {
        let s = self.kind.size() as usize;
        self.bytes
            .chunks_exact(s)
            .map(|b| match self.kind {
                Kind::U8 | Kind::I8 => b[0] as f64,
                Kind::U32 => u32::from_le_bytes(b.try_into().unwrap()) as f64,
                Kind::U64 => u64::from_le_bytes(b.try_into().unwrap()) as f64,
                Kind::F32 => f32::from_le_bytes(b.try_into().unwrap()) as f64,
                Kind::F64 => f64::from_le_bytes(b.try_into().unwrap()),
            })
            .collect()
    }
}

/// The names a granular trajectory may use, in the order of their ids in a file (a frame's entries are sorted by
/// id); a file lists only those its first frame holds (OVITO reads every listed name in frame 0).
pub const NAMES: [&str; 17] = [
    "configuration/step",
    "configuration/dimensions",
    "configuration/box",
    "particles/N",
    "particles/types",
    "particles/typeid",
    "particles/mass",
    "particles/diameter",
    "particles/moment_inertia",
    "particles/position",
    "particles/velocity",
    "particles/angmom",
    "log/time",
    "log/pair_collisions",
    "log/kinetic_energy",
    "log/potential_energy",
    "log/granular/origin",
];

/// A GSD file open for appending frames.
pub struct Writer {
    file: File,
    names: Vec<String>,
    index_location: u64,
    capacity: u64,
    entries: u64,
    frames: u64,
}

fn invalid(what: String) -> std::io::Error {
    std::io::Error::new(std::io::ErrorKind::InvalidData, what)
}

impl Writer {
    /// A new, empty trajectory at `path` (replacing any file there) whose frames hold chunks named `names` (in
    /// [`NAMES`]' order in the file).
    pub fn create(path: &Path, names: &[&str]) -> std::io::Result<Writer> {
        let mut names: Vec<String> = names.iter().map(|n| n.to_string()).collect();
        names.sort_by_key(|n| NAMES.iter().position(|m| m == n).unwrap_or(NAMES.len()));
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir)?;
        }
        let mut file = OpenOptions::new().read(true).write(true).create(true).truncate(true).open(path)?;
        let list: Vec<u8> = names.iter().flat_map(|n| n.bytes().chain([0])).collect();
        let name_blocks = (list.len() as u64 + 1).div_ceil(NAME_BLOCK) + 1;
        let namelist_location = HEADER + INITIAL_ENTRIES * ENTRY;
        let mut header = Vec::with_capacity(HEADER as usize);
        for v in [MAGIC, HEADER, INITIAL_ENTRIES, namelist_location, name_blocks] {
            header.extend(v.to_le_bytes());
        }
        header.extend(SCHEMA_VERSION.to_le_bytes());
        header.extend(GSD_VERSION.to_le_bytes());
        for text in [concat!("granular ", env!("CARGO_PKG_VERSION")), "hoomd"] {
            let mut field = [0u8; 64];
            field[..text.len()].copy_from_slice(text.as_bytes());
            header.extend(field);
        }
        header.resize(HEADER as usize, 0);
        let mut block = vec![0u8; (INITIAL_ENTRIES * ENTRY + name_blocks * NAME_BLOCK) as usize];
        let at = (INITIAL_ENTRIES * ENTRY) as usize;
        block[at..at + list.len()].copy_from_slice(&list);
        file.write_all(&header)?;
        file.write_all(&block)?;
        file.sync_all()?;
        Ok(Writer { file, names, index_location: HEADER, capacity: INITIAL_ENTRIES, entries: 0, frames: 0 })
    }

    /// Open `path` (a trajectory this module wrote) to append after its first `keep` frames. Frames from `keep`
    /// on (a run's snapshots after the checkpoint it resumes from) are dropped by writing the file afresh from
    /// the kept ones, and bytes after the last indexed chunk (a write a killed process left unindexed) are cut,
    /// so that a resumed run's file is byte for byte the uninterrupted run's.
    pub fn append_to(path: &Path, keep: u64) -> std::io::Result<Writer> {
        let file = OpenOptions::new().read(true).write(true).open(path)?;
        let (header, index) = read_index(&file)?;
        let names = read_names(&file, &header)?;
        let frames = index.last().map_or(0, |e| e.frame + 1);
        if frames > keep {
            drop(file);
            let kept: Vec<Vec<Chunk>> = read(path)?.into_iter().take(keep as usize).collect();
            let mut w = Writer::create(path, &names.iter().map(String::as_str).collect::<Vec<_>>())?;
            for f in &kept {
                w.append(f)?;
            }
            return Ok(w);
        }
        let data_end = index.iter().map(|e| e.location + e.n * e.m as u64 * kind_size(e.kind)).max().unwrap_or(0);
        let blocks_end = (header.index_location + header.index_entries * ENTRY)
            .max(header.namelist_location + header.namelist_blocks * NAME_BLOCK);
        file.set_len(data_end.max(blocks_end))?;
        Ok(Writer {
            file,
            names,
            index_location: header.index_location,
            capacity: header.index_entries,
            entries: index.len() as u64,
            frames,
        })
    }

    /// Frames in the file.
    pub fn frames(&self) -> u64 {
        self.frames
    }

    /// Append one frame of `chunks` (names among the file's).
    pub fn append(&mut self, chunks: &[Chunk]) -> std::io::Result<()> {
        let mut chunks: Vec<(u16, &Chunk)> = chunks
            .iter()
            .map(|c| {
                let id = self.names.iter().position(|n| *n == c.name);
                let id = id.ok_or_else(|| invalid(format!("chunk {} is not among the file's names", c.name)));
                id.map(|id| (id as u16, c))
            })
            .collect::<Result<_, _>>()?;
        chunks.sort_by_key(|(id, _)| *id);
        let mut at = self.file.seek(SeekFrom::End(0))?;
        let mut data = Vec::new();
        let mut entries = Vec::with_capacity(chunks.len() * ENTRY as usize);
        for (id, c) in &chunks {
            debug_assert_eq!(c.bytes.len() as u64, c.n * c.m as u64 * c.kind.size(), "{}", c.name);
            for v in [self.frames, c.n, at] {
                entries.extend(v.to_le_bytes());
            }
            entries.extend(c.m.to_le_bytes());
            entries.extend(id.to_le_bytes());
            entries.extend([c.kind as u8, 0]);
            data.extend(&c.bytes);
            at += c.bytes.len() as u64;
        }
        self.file.write_all(&data)?;
        let needed = self.entries + chunks.len() as u64;
        if needed > self.capacity || self.frames >= self.capacity {
            self.grow(needed.max(self.frames + 1))?;
        }
        self.file.write_all_at(&entries, self.index_location + self.entries * ENTRY)?;
        self.entries = needed;
        self.frames += 1;
        Ok(())
    }

    /// Move the index to the end of the file with at least twice the room, then point the header at it.
    fn grow(&mut self, needed: u64) -> std::io::Result<()> {
        let capacity = (2 * self.capacity).max(needed.next_power_of_two());
        let mut index = vec![0u8; (capacity * ENTRY) as usize];
        self.file.read_exact_at(&mut index[..(self.entries * ENTRY) as usize], self.index_location)?;
        let location = self.file.seek(SeekFrom::End(0))?;
        self.file.write_all(&index)?;
        self.file.sync_data()?;
        let mut fields = location.to_le_bytes().to_vec();
        fields.extend(capacity.to_le_bytes());
        self.file.write_all_at(&fields, 8)?;
        (self.index_location, self.capacity) = (location, capacity);
        Ok(())
    }
}

/// The header fields a reader needs.
struct Header {
    index_location: u64,
    index_entries: u64,
    namelist_location: u64,
    namelist_blocks: u64,
}

/// One index entry.
struct Entry {
    frame: u64,
    n: u64,
    location: u64,
    m: u32,
    id: u16,
    kind: u8,
}

fn kind_size(id: u8) -> u64 {
    Kind::from_id(id).map_or(0, Kind::size)
}

fn u64_at(b: &[u8], at: usize) -> u64 {
    u64::from_le_bytes(b[at..at + 8].try_into().unwrap())
}

fn read_index(mut file: &File) -> std::io::Result<(Header, Vec<Entry>)> {
    let mut h = [0u8; HEADER as usize];
    file.seek(SeekFrom::Start(0))?;
    file.read_exact(&mut h)?;
    if u64_at(&h, 0) != MAGIC {
        return Err(invalid("not a GSD file".into()));
    }
    let header = Header {
        index_location: u64_at(&h, 8),
        index_entries: u64_at(&h, 16),
        namelist_location: u64_at(&h, 24),
        namelist_blocks: u64_at(&h, 32),
    };
    let mut raw = vec![0u8; (header.index_entries * ENTRY) as usize];
    file.read_exact_at(&mut raw, header.index_location)?;
    let entries = raw
        .chunks_exact(ENTRY as usize)
        .map(|e| Entry {
            frame: u64_at(e, 0),
            n: u64_at(e, 8),
            location: u64_at(e, 16),
            m: u32::from_le_bytes(e[24..28].try_into().unwrap()),
            id: u16::from_le_bytes(e[28..30].try_into().unwrap()),
            kind: e[30],
        })
        .take_while(|e| e.location != 0)
        .collect();
    Ok((header, entries))
}

/// The file's chunk names, in the order of their ids.
fn read_names(file: &File, header: &Header) -> std::io::Result<Vec<String>> {
    let mut names = vec![0u8; (header.namelist_blocks * NAME_BLOCK) as usize];
    file.read_exact_at(&mut names, header.namelist_location)?;
    Ok(names
        .split(|b| *b == 0)
        .take_while(|n| !n.is_empty())
        .map(|n| String::from_utf8_lossy(n).into_owned())
        .collect())
}

/// The names of `chunks`, for [`Writer::create`].
pub fn names_of(chunks: &[Chunk]) -> Vec<&str> {
    chunks.iter().map(|c| c.name.as_str()).collect()
}

/// Every frame of a GSD file, each as its chunks (only those the frame itself holds). For tests and tools; it
/// reads files of this module and any GSD 2 file whose chunk types it knows.
pub fn read(path: &Path) -> std::io::Result<Vec<Vec<Chunk>>> {
    let file = File::open(path)?;
    let (header, index) = read_index(&file)?;
    let names = read_names(&file, &header)?;
    let mut frames: Vec<Vec<Chunk>> = vec![];
    for e in index {
        let kind = Kind::from_id(e.kind).ok_or_else(|| invalid(format!("chunk type {}", e.kind)))?;
        let name = names.get(e.id as usize).ok_or_else(|| invalid(format!("name id {}", e.id)))?.clone();
        let mut bytes = vec![0u8; (e.n * e.m as u64 * kind.size()) as usize];
        file.read_exact_at(&mut bytes, e.location)?;
        while frames.len() <= e.frame as usize {
            frames.push(vec![]);
        }
        frames[e.frame as usize].push(Chunk { name, kind, n: e.n, m: e.m, bytes });
    }
    Ok(frames)
}

/// One frame of discs read back in the scene's coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Discs {
    /// Simulated time (`log/time`; the step where a file has no time).
    pub time: f64,
    /// Positions: the stored ones plus the box centre (`log/granular/origin` + L/2; a file without an origin is
    /// centred on 0).
    pub pos: Vec<Vector>,
    /// Velocities.
    pub vel: Vec<Vector>,
    /// Radii (half the diameters; default diameter 1).
    pub radius: Vec<f64>,
    /// Masses (default 1).
    pub mass: Vec<f64>,
    /// Angular velocities ω = P_z/(2 I_zz) for discs with a moment of inertia (spheres: ω_a = P_a/(2 I_aa), the
    /// identity orientation's quaternion; empty when the file has none).
    pub omega: Vec<Spin>,
}

/// Every frame of a GSD trajectory of this library's dimension (2D: discs, 3D: spheres) as discs (a chunk missing from a frame is frame 0's, as the `hoomd` schema
/// says, or its default).
pub fn read_discs(path: &Path) -> std::io::Result<Vec<Discs>> {
    let frames = read(path)?;
    let empty = vec![];
    let first = frames.first().unwrap_or(&empty);
    frames
        .iter()
        .map(|f| {
            let get = |name: &str| {
                let own = f.iter().find(|c| c.name == name);
                own.or_else(|| first.iter().find(|c| c.name == name)).map(Chunk::values)
            };
            if get("configuration/dimensions").is_none_or(|d| d[0] != DIM as f64) {
                return Err(invalid(format!("not a {DIM}D trajectory (configuration/dimensions is not {DIM})")));
            }
            let n = get("particles/N").map_or(0, |v| v[0] as usize);
            let l = get("configuration/box").ok_or_else(|| invalid("no configuration/box".into()))?;
            let origin = get("log/granular/origin").unwrap_or((0..DIM).map(|a| -0.5 * l[a]).collect());
            let centre: Vector = std::array::from_fn(|a| origin[a] + 0.5 * l[a]);
            let rows = |name: &str, m: usize| get(name).filter(|v| v.len() == n * m);
            let vectors = |v: Option<Vec<f64>>, shift: Vector| -> Vec<Vector> {
                v.map_or(vec![ZERO; n], |v| v.chunks(3).map(|r| std::array::from_fn(|a| r[a] + shift[a])).collect())
            };
            let moment = rows("particles/moment_inertia", 3);
            // ω about axis a (2D: z only) from the quaternion angmom's component 1 + a and I_aa.
            let spin = |p: &[f64], i: &[f64], a: usize| if i[a] > 0.0 { p[1 + a] / (2.0 * i[a]) } else { 0.0 };
            let omega = match (rows("particles/angmom", 4), moment) {
                (Some(p), Some(i)) => (0..n)
                    .map(|k| {
                        let (p, i) = (&p[4 * k..4 * k + 4], &i[3 * k..3 * k + 3]);
                        #[cfg(not(feature = "dim3"))]
                        let w = spin(p, i, 2);
                        #[cfg(feature = "dim3")]
                        let w = std::array::from_fn(|a| spin(p, i, a));
                        w
                    })
                    .collect(),
                _ => vec![],
            };
            Ok(Discs {
                time: get("log/time").or_else(|| get("configuration/step")).map_or(0.0, |t| t[0]),
                pos: vectors(rows("particles/position", 3), centre),
                vel: vectors(rows("particles/velocity", 3), ZERO),
                radius: rows("particles/diameter", 1).map_or(vec![0.5; n], |d| d.iter().map(|d| 0.5 * d).collect()),
                mass: rows("particles/mass", 1).unwrap_or(vec![1.0; n]),
                omega,
            })
        })
        .collect()
}

/// What a frame of discs holds, in the scene's own coordinates.
pub struct DiscFrame<'a> {
    /// Snapshot number (HOOMD's step).
    pub step: u64,
    /// Simulated time.
    pub time: f64,
    /// Pair collisions so far.
    pub pair_collisions: u64,
    /// Kinetic and potential energy.
    pub energies: [f64; 2],
    /// The box's lower-left corner and sides.
    pub origin: Vector,
    /// The box's sides.
    pub length: Vector,
    /// Each disc's position, velocity, radius and mass.
    pub discs: &'a [(Vector, Vector, f64, f64)],
    /// Each disc's angular velocity and moment of inertia (empty for smooth discs).
    pub spin: &'a [(Spin, f64)],
    /// Whether to write the attributes (frame 0).
    pub attributes: bool,
}

/// HOOMD's angular momentum quaternion (its conjugate momentum, 2 I ω in the vector part at the identity
/// orientation): a disc's about z, a sphere's three.
fn angmom(w: Spin, i: f64) -> [f32; 4] {
    #[cfg(not(feature = "dim3"))]
    {
        [0.0, 0.0, 0.0, (2.0 * i * w) as f32]
    }
    #[cfg(feature = "dim3")]
    {
        [0.0, (2.0 * i * w[0]) as f32, (2.0 * i * w[1]) as f32, (2.0 * i * w[2]) as f32]
    }
}

/// The chunks of one frame of discs (module docs: the layout).
pub fn disc_chunks(f: &DiscFrame) -> Vec<Chunk> {
    let centre: Vector = std::array::from_fn(|a| f.origin[a] + 0.5 * f.length[a]);
    // A vector's three components (a disc's z = 0), shifted by `by`.
    let triple =
        |v: &Vector, by: &Vector| std::array::from_fn::<f64, 3, _>(|a| if a < DIM { v[a] - by[a] } else { 0.0 });
    let n = f.discs.len();
    let lz = if DIM == 3 { f.length[DIM - 1] as f32 } else { 0.0 };
    let mut out = vec![
        Chunk::scalar("configuration/step", Kind::U64, f.step.to_le_bytes().to_vec()),
        Chunk::scalar("configuration/dimensions", Kind::U8, vec![DIM as u8]),
        Chunk::f32("configuration/box", 1, [f.length[0] as f32, f.length[1] as f32, lz, 0.0, 0.0, 0.0]),
        Chunk::scalar("particles/N", Kind::U32, (n as u32).to_le_bytes().to_vec()),
        Chunk::f32("particles/position", 3, f.discs.iter().flat_map(|d| triple(&d.0, &centre)).map(|v| v as f32)),
        Chunk::f32("particles/velocity", 3, f.discs.iter().flat_map(|d| triple(&d.1, &ZERO)).map(|v| v as f32)),
        Chunk::scalar("log/time", Kind::F64, f.time.to_le_bytes().to_vec()),
        Chunk::scalar("log/pair_collisions", Kind::U64, f.pair_collisions.to_le_bytes().to_vec()),
        Chunk::scalar("log/kinetic_energy", Kind::F64, f.energies[0].to_le_bytes().to_vec()),
        Chunk::scalar("log/potential_energy", Kind::F64, f.energies[1].to_le_bytes().to_vec()),
    ];
    if !f.spin.is_empty() {
        out.push(Chunk::f32("particles/angmom", 4, f.spin.iter().flat_map(|&(w, i)| angmom(w, i))));
    }
    if f.attributes {
        // Species: each distinct (radius, mass), named A, B, … in order of first appearance.
        let mut species: Vec<(f64, f64)> = vec![];
        let typeid: Vec<u32> = f
            .discs
            .iter()
            .map(|d| match species.iter().position(|s| *s == (d.2, d.3)) {
                Some(k) => k as u32,
                None => {
                    species.push((d.2, d.3));
                    species.len() as u32 - 1
                }
            })
            .collect();
        let width = species.len().to_string().len() + 2;
        let names: Vec<u8> = (0..species.len()).flat_map(|k| type_name(k, width)).collect();
        out.push(Chunk {
            name: "particles/types".into(),
            kind: Kind::I8,
            n: species.len() as u64,
            m: width as u32,
            bytes: names,
        });
        out.push(Chunk {
            name: "particles/typeid".into(),
            kind: Kind::U32,
            n: n as u64,
            m: 1,
            bytes: typeid.iter().flat_map(|t| t.to_le_bytes()).collect(),
        });
        out.push(Chunk::f32("particles/mass", 1, f.discs.iter().map(|d| d.3 as f32)));
        out.push(Chunk::f32("particles/diameter", 1, f.discs.iter().map(|d| (2.0 * d.2) as f32)));
        if !f.spin.is_empty() {
            out.push(Chunk::f32(
                "particles/moment_inertia",
                3,
                f.spin.iter().flat_map(|&(_, i)| if DIM == 2 { [0.0, 0.0, i as f32] } else { [i as f32; 3] }),
            ));
        }
        out.push(Chunk {
            name: "log/granular/origin".into(),
            kind: Kind::F64,
            n: 1,
            m: DIM as _,
            bytes: f.origin.iter().flat_map(|v| v.to_le_bytes()).collect(),
        });
    }
    out
}

/// Type `k`'s name (A, B, …, Z, then A1, B1, …), null-padded to `width` bytes.
fn type_name(k: usize, width: usize) -> Vec<u8> {
    let mut name = char::from(b'A' + (k % 26) as u8).to_string();
    if k >= 26 {
        name.push_str(&(k / 26).to_string());
    }
    let mut bytes = name.into_bytes();
    bytes.resize(width, 0);
    bytes
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(step: u64, discs: &[([f64; 2], [f64; 2], f64, f64)], spin: &[(f64, f64)]) -> Vec<Chunk> {
        disc_chunks(&DiscFrame {
            step,
            time: step as f64 * 0.5,
            pair_collisions: 10 * step,
            energies: [1.0, 2.0],
            origin: [-1.0, 0.0],
            length: [4.0, 6.0],
            discs,
            spin,
            attributes: step == 0,
        })
    }

    #[test]
    fn frames_read_back_with_positions_about_the_box_centre_and_the_index_grows() {
        let path = std::env::temp_dir().join(format!("granular-gsd-{}.gsd", std::process::id()));
        let discs = [([0.0, 1.0], [0.5, -0.25], 0.5, 1.0), ([2.0, 5.0], [0.0, 1.0], 0.25, 0.5)];
        let mut w = Writer::create(&path, &NAMES).unwrap();
        // 40 frames of 10 chunks overflow the initial 256 entries: the index moves once.
        for step in 0..40 {
            w.append(&frame(step, &discs, &[(3.0, 0.125), (-1.0, 0.0625)])).unwrap();
        }
        let frames = read(&path).unwrap();
        assert_eq!(frames.len(), 40);
        let get = |f: &[Chunk], name: &str| f.iter().find(|c| c.name == name).unwrap().values();
        // Box centre (1, 3): positions (−1, −2, 0) and (1, 2, 0).
        assert_eq!(get(&frames[7], "particles/position"), [-1.0, -2.0, 0.0, 1.0, 2.0, 0.0]);
        assert_eq!(get(&frames[7], "configuration/box"), [4.0, 6.0, 0.0, 0.0, 0.0, 0.0]);
        assert_eq!(get(&frames[39], "configuration/step"), [39.0]);
        assert_eq!(get(&frames[39], "particles/angmom"), [0.0, 0.0, 0.0, 0.75, 0.0, 0.0, 0.0, -0.125]);
        assert_eq!(get(&frames[0], "particles/typeid"), [0.0, 1.0]);
        assert_eq!(get(&frames[0], "particles/diameter"), [1.0, 0.5]);
        assert!(frames[1].iter().all(|c| c.name != "particles/typeid"), "attributes in frame 0 only");
        // As discs: the scene's coordinates, frame 0's attributes in every frame, ω back from P_z = 2Iω.
        let d = read_discs(&path).unwrap();
        assert_eq!((d[7].pos.clone(), d[7].vel[0], d[7].time), (vec![[0.0, 1.0], [2.0, 5.0]], [0.5, -0.25], 3.5));
        assert_eq!(
            (d[7].radius.clone(), d[7].mass.clone(), d[7].omega.clone()),
            (vec![0.5, 0.25], vec![1.0, 0.5], vec![3.0, -1.0])
        );
        // Resuming after frame 25: frames 25 on are dropped, the next one is frame 25, and the file is the one
        // written straight through.
        let mut w = Writer::append_to(&path, 25).unwrap();
        assert_eq!(w.frames(), 25);
        w.append(&frame(25, &discs, &[(3.0, 0.125), (-1.0, 0.0625)])).unwrap();
        let frames = read(&path).unwrap();
        assert_eq!(frames.len(), 26);
        assert_eq!(get(&frames[25], "configuration/step"), [25.0]);
        let straight = path.with_extension("straight.gsd");
        let mut s = Writer::create(&straight, &NAMES).unwrap();
        for step in 0..26 {
            s.append(&frame(step, &discs, &[(3.0, 0.125), (-1.0, 0.0625)])).unwrap();
        }
        assert!(std::fs::read(&path).unwrap() == std::fs::read(&straight).unwrap());
        // Bytes a killed write left after the last frame are cut before the next one.
        std::fs::OpenOptions::new().append(true).open(&path).unwrap().write_all(&[7; 100]).unwrap();
        let mut w = Writer::append_to(&path, 26).unwrap();
        w.append(&frame(26, &discs, &[(3.0, 0.125), (-1.0, 0.0625)])).unwrap();
        s.append(&frame(26, &discs, &[(3.0, 0.125), (-1.0, 0.0625)])).unwrap();
        assert!(std::fs::read(&path).unwrap() == std::fs::read(&straight).unwrap());
        std::fs::remove_file(&path).unwrap();
        std::fs::remove_file(&straight).unwrap();
    }

    #[test]
    fn type_names_are_letters_then_numbered() {
        assert_eq!(type_name(0, 3), b"A\0\0");
        assert_eq!(type_name(27, 3), b"B1\0");
    }
}
