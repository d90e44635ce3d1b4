//! The fluid frames: a compact f32 snapshot of the particle fields, streamed into a VTK XML
//! unstructured grid (`.vtu`) with its data appended raw.
//!
//! vtkio builds the whole document in memory (the model, its base64 encoding and the XML
//! text: about 1 KB a particle), which at 1 M particles is three times the solver's own
//! memory. A frame here is a 56-byte-a-particle snapshot, written straight to the file
//! through a buffer, in the format ParaView reads natively (`format="appended"`,
//! `encoding="raw"`, UInt64 block headers). f32 keeps 7 significant digits, enough to
//! look at a flow; the CSV outputs (time series, probes, bodies) stay in f64.
//! Boundary and body files are small and still go through vtkio ([`super::vtk`]).

use crate::error::RunError;
use crate::particles::Fluid;
use std::io::{BufWriter, Write};
use std::path::Path;

/// One point-data array of a frame.
struct Array {
    name: &'static str,
    /// Components stored per point (2 for a 2D vector, written with z = 0).
    stored: usize,
    /// Components written per point (3 for a vector).
    written: usize,
    data: Data,
}

enum Data {
    F32(Vec<f32>),
    I32(Vec<i32>),
    /// The length of the 2D vectors of array `k` of the frame, computed while writing
    /// (the speed: 4 bytes a particle not held in the snapshot).
    NormOf(usize),
}

impl Array {
    fn scalars(name: &'static str, v: impl Iterator<Item = f64>) -> Self {
        Self {
            name,
            stored: 1,
            written: 1,
            data: Data::F32(v.map(|x| x as f32).collect()),
        }
    }

    fn vectors(name: &'static str, v: &[crate::math::Vec2]) -> Self {
        Self {
            name,
            stored: 2,
            written: 3,
            data: Data::F32(v.iter().flat_map(|p| [p.x as f32, p.y as f32]).collect()),
        }
    }

    fn bytes(&self, n: usize) -> u64 {
        (n * self.written * 4) as u64
    }

    fn type_name(&self) -> &'static str {
        match self.data {
            Data::F32(_) | Data::NormOf(_) => "Float32",
            Data::I32(_) => "Int32",
        }
    }

    /// The raw little-endian block, z = 0 filled in for 2D vectors; `arrays` are the
    /// frame's arrays, which a [`Data::NormOf`] reads.
    fn write(&self, arrays: &[Array], out: &mut impl Write) -> std::io::Result<()> {
        match &self.data {
            Data::NormOf(k) => {
                // From the f32 components: within one f32 ulp of the rounded f64 speed.
                let Data::F32(v) = &arrays[*k].data else {
                    unreachable!("the speed is the length of an f32 vector array")
                };
                for p in v.chunks_exact(2) {
                    let norm = libm::hypot(p[0] as f64, p[1] as f64) as f32;
                    out.write_all(&norm.to_le_bytes())?;
                }
            }
            Data::F32(v) => {
                for p in v.chunks_exact(self.stored) {
                    for c in 0..self.written {
                        out.write_all(&p.get(c).copied().unwrap_or(0.0).to_le_bytes())?;
                    }
                }
            }
            Data::I32(v) => {
                for x in v {
                    out.write_all(&x.to_le_bytes())?;
                }
            }
        }
        Ok(())
    }
}

/// The fluid's fields at one output time, copied so that they can be written while the
/// simulation goes on.
pub struct FluidFrame {
    n: usize,
    points: Array,
    arrays: Vec<Array>,
}

impl FluidFrame {
    /// Copies every per-particle field of `f`.
    pub fn new(f: &Fluid) -> Self {
        let mut arrays = vec![
            // Array 0: the speed below is its length.
            Array::vectors("velocity", &f.vel),
            Array::scalars("pressure", f.pressure.iter().copied()),
            Array::scalars("density", f.rho.iter().copied()),
            Array::scalars("mass", f.mass.iter().copied()),
            Array::vectors("acceleration", &f.acc),
            Array::scalars("density_rate", f.drho.iter().copied()),
            Array {
                name: "viscous_stress",
                stored: 3,
                written: 3,
                data: Data::F32(f.tau.iter().flatten().map(|&x| x as f32).collect()),
            },
            Array {
                name: "speed",
                stored: 1,
                written: 1,
                data: Data::NormOf(0),
            },
            Array {
                name: "id",
                stored: 1,
                written: 1,
                data: Data::I32(f.id.iter().map(|&i| i as i32).collect()),
            },
        ];
        if !f.xsph.is_empty() {
            arrays.push(Array::vectors("xsph_correction", &f.xsph));
        }
        if !f.temp.is_empty() {
            arrays.push(Array::scalars("temperature", f.temp.iter().copied()));
            arrays.push(Array::scalars("temperature_rate", f.dtemp.iter().copied()));
        }
        Self {
            n: f.len(),
            points: Array::vectors("Points", &f.pos),
            arrays,
        }
    }

    /// Writes the frame to `path` (through a temporary file and a rename, so a reader never
    /// sees half a frame).
    pub fn write(&self, path: &Path) -> Result<(), RunError> {
        let tmp = path.with_extension("vtu.tmp");
        if let Err(e) = self.write_to(&tmp) {
            // A full disk leaves a part of the frame: it is no output.
            let _ = std::fs::remove_file(&tmp);
            return Err(RunError::io(path, &e));
        }
        std::fs::rename(&tmp, path).map_err(|e| RunError::io(path, &e))
    }

    fn write_to(&self, path: &Path) -> std::io::Result<()> {
        let n = self.n;
        let mut out = BufWriter::with_capacity(1 << 20, std::fs::File::create(path)?);
        // Offsets into the appended block: each array is a u64 byte count and its bytes.
        let mut offset = 0u64;
        let mut next = |bytes: u64| {
            let o = offset;
            offset += 8 + bytes;
            o
        };
        let mut xml = String::new();
        xml.push_str("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n");
        xml.push_str(&format!(
            "    <Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{n}\">\n      <PointData>\n"
        ));
        for a in &self.arrays {
            xml.push_str(&format!(
                "        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" offset=\"{}\"/>\n",
                a.type_name(),
                a.name,
                a.written,
                next(a.bytes(n))
            ));
        }
        xml.push_str("      </PointData>\n      <Points>\n");
        xml.push_str(&format!(
            "        <DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"appended\" offset=\"{}\"/>\n",
            next(self.points.bytes(n))
        ));
        let cell_bytes = (n * 4) as u64;
        xml.push_str("      </Points>\n      <Cells>\n");
        xml.push_str(&format!(
            "        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"appended\" offset=\"{}\"/>\n",
            next(cell_bytes)
        ));
        xml.push_str(&format!(
            "        <DataArray type=\"Int32\" Name=\"offsets\" format=\"appended\" offset=\"{}\"/>\n",
            next(cell_bytes)
        ));
        xml.push_str(&format!(
            "        <DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"{}\"/>\n",
            next(n as u64)
        ));
        xml.push_str("      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n_");
        out.write_all(xml.as_bytes())?;
        for a in &self.arrays {
            out.write_all(&a.bytes(n).to_le_bytes())?;
            a.write(&self.arrays, &mut out)?;
        }
        out.write_all(&self.points.bytes(n).to_le_bytes())?;
        self.points.write(&[], &mut out)?;
        // One vertex cell per particle.
        out.write_all(&cell_bytes.to_le_bytes())?;
        for i in 0..n as i32 {
            out.write_all(&i.to_le_bytes())?;
        }
        out.write_all(&cell_bytes.to_le_bytes())?;
        for i in 1..=n as i32 {
            out.write_all(&i.to_le_bytes())?;
        }
        const VTK_VERTEX: u8 = 1;
        out.write_all(&(n as u64).to_le_bytes())?;
        for _ in 0..n {
            out.write_all(&[VTK_VERTEX])?;
        }
        out.write_all(b"\n  </AppendedData>\n</VTKFile>\n")?;
        out.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec2;

    /// The f32 values of the appended block at `offset` (after its u64 byte count).
    fn block(bytes: &[u8], data_start: usize, offset: usize) -> Vec<f32> {
        let at = data_start + offset;
        let len = u64::from_le_bytes(bytes[at..at + 8].try_into().unwrap()) as usize;
        bytes[at + 8..at + 8 + len]
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
            .collect()
    }

    fn offset_of(xml: &str, tag: &str) -> usize {
        let at = xml.find(tag).expect("array declared");
        let rest = &xml[at..];
        let o = rest.find("offset=\"").unwrap() + 8;
        rest[o..o + rest[o..].find('"').unwrap()].parse().unwrap()
    }

    #[test]
    fn appended_blocks_hold_the_fields_at_their_offsets() {
        let mut f = Fluid::default();
        f.push(Vec2::new(0.5, 1.5), Vec2::new(1.0, -2.0), 1000.0, 0.25);
        f.push(Vec2::new(2.0, 3.0), Vec2::new(0.0, 4.0), 1001.0, 0.25);
        f.pressure = vec![10.0, 20.0];
        let path = std::env::temp_dir().join(format!("sphfsi-vtu-{}.vtu", std::process::id()));
        FluidFrame::new(&f).write(&path).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        std::fs::remove_file(&path).unwrap();
        let start = bytes.windows(2).position(|w| w == b"\n_").unwrap() + 2;
        let xml = String::from_utf8_lossy(&bytes[..start]).into_owned();
        assert!(xml.contains("NumberOfPoints=\"2\" NumberOfCells=\"2\""));
        let vel = block(&bytes, start, offset_of(&xml, "Name=\"velocity\""));
        assert_eq!(vel, [1.0, -2.0, 0.0, 0.0, 4.0, 0.0]);
        let p = block(&bytes, start, offset_of(&xml, "Name=\"pressure\""));
        assert_eq!(p, [10.0, 20.0]);
        let rho = block(&bytes, start, offset_of(&xml, "Name=\"density\""));
        assert_eq!(rho, [1000.0, 1001.0]);
        // The speed is written from the velocity (5^½ and 4).
        let speed = block(&bytes, start, offset_of(&xml, "Name=\"speed\""));
        assert_eq!(speed, [5f32.sqrt(), 4.0]);
        let pts = block(&bytes, start, offset_of(&xml, "<Points>"));
        assert_eq!(pts, [0.5, 1.5, 0.0, 2.0, 3.0, 0.0]);
        // Cells: connectivity 0, 1; offsets 1, 2; types VTK_VERTEX; then the closing tags.
        let conn = offset_of(&xml, "Name=\"connectivity\"");
        let at = start + conn + 8;
        assert_eq!(&bytes[at..at + 8], &[0, 0, 0, 0, 1, 0, 0, 0]);
        let types = start + offset_of(&xml, "Name=\"types\"") + 8;
        assert_eq!(&bytes[types..types + 2], &[1, 1]);
        assert!(bytes.ends_with(b"</AppendedData>\n</VTKFile>\n"));
        assert!(!xml.contains("xsph_correction"), "XSPH off: no array");
    }
}
