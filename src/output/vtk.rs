//! ParaView output: one `.vtu` (XML unstructured grid of vertex cells) per output time via
//! vtkio, and a `.pvd` collection that lists them with their times.

use super::write_atomic;
use crate::error::RunError;
use crate::particles::Boundary;
use std::path::{Path, PathBuf};
use vtkio::model::*;

fn scalars(name: &str, data: Vec<f64>) -> Attribute {
    Attribute::DataArray(DataArrayBase {
        name: name.to_string(),
        elem: ElementType::Scalars {
            num_comp: 1,
            lookup_table: None,
        },
        data: IOBuffer::F64(data),
    })
}

fn vectors(name: &str, data: Vec<f64>) -> Attribute {
    Attribute::DataArray(DataArrayBase {
        name: name.to_string(),
        elem: ElementType::Vectors,
        data: IOBuffer::F64(data),
    })
}

fn ids(name: &str, data: Vec<i32>) -> Attribute {
    Attribute::DataArray(DataArrayBase {
        name: name.to_string(),
        elem: ElementType::Scalars {
            num_comp: 1,
            lookup_table: None,
        },
        data: IOBuffer::I32(data),
    })
}

fn xyz(v: &[crate::math::Vec2]) -> Vec<f64> {
    v.iter().flat_map(|p| [p.x, p.y, 0.0]).collect()
}

fn write_points(
    path: &Path,
    points: Vec<f64>,
    n: usize,
    point_data: Vec<Attribute>,
) -> Result<(), RunError> {
    let cells = Cells {
        cell_verts: VertexNumbers::XML {
            connectivity: (0..n as u64).collect(),
            offsets: (1..=n as u64).collect(),
        },
        types: vec![CellType::Vertex; n],
    };
    write_grid(path, points, cells, point_data)
}

fn write_grid(
    path: &Path,
    points: Vec<f64>,
    cells: Cells,
    point_data: Vec<Attribute>,
) -> Result<(), RunError> {
    let vtk = Vtk {
        version: Version { major: 1, minor: 0 },
        title: String::new(),
        byte_order: ByteOrder::LittleEndian,
        file_path: None,
        data: DataSet::inline(UnstructuredGridPiece {
            points: IOBuffer::F64(points),
            cells,
            data: Attributes {
                point: point_data,
                cell: vec![],
            },
        }),
    };
    // Encoded in memory and renamed into place: a kill leaves no half-written frame.
    let mut bytes = Vec::new();
    vtk.write_xml(&mut bytes)
        .map_err(|e| RunError::output(path, e))?;
    write_atomic(path, &bytes)
}

/// Writes the boundary particles with normals, velocities and owners.
pub fn write_boundary(path: &Path, b: &Boundary) -> Result<(), RunError> {
    let n = b.len();
    let data = vec![
        vectors("normal", xyz(&b.normal)),
        vectors("velocity", xyz(&b.vel)),
        vectors("no_slip_velocity", xyz(&b.vel_ghost)),
        scalars("pressure", b.pressure.clone()),
        scalars("temperature", b.temp.clone()),
        ids("owner", b.owner.iter().map(|&o| o as i32).collect()),
    ];
    write_points(path, xyz(&b.pos), n, data)
}

/// Writes each body's outline (a closed polyline cell) and its boundary particles (vertex
/// cells), with the owner on every point.
pub fn write_bodies(path: &Path, sim: &crate::Simulation) -> Result<(), RunError> {
    let b = &sim.boundary;
    let mut pts: Vec<crate::math::Vec2> = Vec::new();
    let mut owner: Vec<i32> = Vec::new();
    let mut connectivity: Vec<u64> = Vec::new();
    let mut offsets: Vec<u64> = Vec::new();
    let mut types = Vec::new();
    for body in sim.bodies() {
        let outline = sim.case.bodies[&body.name].shape.outline(b.spacing);
        let (s, c) = libm::sincos(body.angle);
        let start = pts.len() as u64;
        for q in &outline {
            pts.push(body.position + crate::math::Vec2::new(c * q.x - s * q.y, s * q.x + c * q.y));
            owner.push(body.owner as i32);
        }
        connectivity.extend((0..outline.len() as u64).map(|i| start + i));
        connectivity.push(start);
        offsets.push(connectivity.len() as u64);
        types.push(CellType::PolyLine);
        for k in (0..b.len()).filter(|&k| b.owner[k] == body.owner) {
            connectivity.push(pts.len() as u64);
            offsets.push(connectivity.len() as u64);
            types.push(CellType::Vertex);
            pts.push(b.pos[k]);
            owner.push(body.owner as i32);
        }
    }
    let cells = Cells {
        cell_verts: VertexNumbers::XML {
            connectivity,
            offsets,
        },
        types,
    };
    write_grid(path, xyz(&pts), cells, vec![ids("owner", owner)])
}

/// A `.pvd` collection being built frame by frame.
#[derive(Debug)]
pub struct PvdSeries {
    path: PathBuf,
    entries: Vec<(f64, String)>,
}

impl PvdSeries {
    /// A new, empty series written to `path`.
    pub fn new(path: PathBuf) -> Self {
        Self::with_entries(path, Vec::new())
    }

    /// A series that already lists `entries` (a resumed run's).
    pub fn with_entries(path: PathBuf, entries: Vec<(f64, String)>) -> Self {
        Self { path, entries }
    }

    /// The frames listed: time and file.
    pub fn entries(&self) -> &[(f64, String)] {
        &self.entries
    }

    /// Adds a frame (`file` relative to the `.pvd`) and rewrites the collection.
    pub fn push(&mut self, time: f64, file: String) -> Result<(), RunError> {
        self.entries.push((time, file));
        self.rewrite()
    }

    /// Writes the collection as it stands.
    pub fn rewrite(&self) -> Result<(), RunError> {
        let mut s = String::from(
            "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n",
        );
        for (t, f) in &self.entries {
            s.push_str(&format!(
                "    <DataSet timestep=\"{t:.9e}\" group=\"\" part=\"0\" file=\"{f}\"/>\n"
            ));
        }
        s.push_str("  </Collection>\n</VTKFile>\n");
        write_atomic(&self.path, s.as_bytes())
    }
}
