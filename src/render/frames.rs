//! Reading a run's fluid frames: the frames `fluid.pvd` lists and the arrays of one frame
//! (the raw appended VTU of [`crate::output::vtu`]).

use super::error::RenderError;
use super::options::Field;
use std::io::{Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};

/// One frame of `fluid.pvd`.
#[derive(Debug, Clone)]
pub struct FrameRef {
    /// Simulated time (s).
    pub time: f64,
    /// The `.vtu` file.
    pub path: PathBuf,
}

impl FrameRef {
    /// The file's stem (`fluid_000012`), which names the picture.
    pub fn stem(&self) -> String {
        self.path
            .file_stem()
            .map_or_else(|| "frame".into(), |s| s.to_string_lossy().into_owned())
    }
}

/// The value of attribute `name` in the XML tag `tag`.
fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let at = tag.find(&key)? + key.len();
    let len = tag[at..].find('"')?;
    Some(&tag[at..at + len])
}

/// The `<NAME ...>` tags of `xml`, in order.
fn tags<'a>(xml: &'a str, name: &str) -> impl Iterator<Item = &'a str> + 'a {
    let open = format!("<{name} ");
    let found: Vec<&'a str> = xml
        .match_indices(open.as_str())
        .filter_map(|(at, _)| Some(&xml[at..at + xml[at..].find('>')?]))
        .collect();
    found.into_iter()
}

/// The frames `dir/fluid.pvd` lists, in its order.
pub fn list_frames(dir: &Path) -> Result<Vec<FrameRef>, RenderError> {
    let pvd = dir.join("fluid.pvd");
    if !pvd.is_file() {
        return Err(RenderError::NotARun {
            dir: dir.to_path_buf(),
        });
    }
    let text = std::fs::read_to_string(&pvd).map_err(|e| RenderError::read(&pvd, e))?;
    let mut frames = Vec::new();
    for tag in tags(&text, "DataSet") {
        let bad = || RenderError::bad(&pvd, format!("a DataSet without timestep and file: {tag}"));
        let time: f64 = attr(tag, "timestep")
            .and_then(|t| t.parse().ok())
            .ok_or_else(bad)?;
        let file = attr(tag, "file").ok_or_else(bad)?;
        frames.push(FrameRef {
            time,
            path: dir.join(file),
        });
    }
    if frames.is_empty() {
        return Err(RenderError::NoFrames { path: pvd });
    }
    Ok(frames)
}

/// An array declared in a VTU header.
#[derive(Debug, Clone)]
struct Declared {
    name: String,
    kind: String,
    components: usize,
    offset: u64,
}

/// The header of a fluid frame: its point count and where each array is.
#[derive(Debug)]
pub struct FluidFile {
    path: PathBuf,
    file: std::fs::File,
    points: usize,
    /// Byte position of the appended block (just after its `_`).
    data_start: u64,
    arrays: Vec<Declared>,
    positions: Declared,
}

/// A frame's header is a few kilobytes: more than this without the data's start is no
/// frame of sphfsi's.
const MAX_HEADER: usize = 1 << 20;

impl FluidFile {
    /// Opens `path` and reads its header.
    pub fn open(path: &Path) -> Result<Self, RenderError> {
        let mut file = std::fs::File::open(path).map_err(|e| RenderError::read(path, e))?;
        let mut head = Vec::new();
        let mut chunk = [0u8; 8192];
        let marker = b"<AppendedData encoding=\"raw\">";
        let data_start = loop {
            let n = file
                .read(&mut chunk)
                .map_err(|e| RenderError::read(path, e))?;
            if n == 0 || head.len() > MAX_HEADER {
                return Err(RenderError::bad(
                    path,
                    "no raw appended data block (not a fluid frame written by sphfsi)",
                ));
            }
            head.extend_from_slice(&chunk[..n]);
            if let Some(m) = head.windows(marker.len()).position(|w| w == marker)
                && let Some(u) = head[m..].iter().position(|&b| b == b'_')
            {
                break (m + u + 1) as u64;
            }
        };
        let xml = String::from_utf8_lossy(&head[..data_start as usize]).into_owned();
        let points: usize = tags(&xml, "Piece")
            .next()
            .and_then(|t| attr(t, "NumberOfPoints"))
            .and_then(|n| n.parse().ok())
            .ok_or_else(|| RenderError::bad(path, "no NumberOfPoints"))?;
        let declared = |tag: &str| -> Option<Declared> {
            Some(Declared {
                name: attr(tag, "Name").unwrap_or("").to_string(),
                kind: attr(tag, "type")?.to_string(),
                components: attr(tag, "NumberOfComponents").map_or(Some(1), |c| c.parse().ok())?,
                offset: attr(tag, "offset")?.parse().ok()?,
            })
        };
        let section = |open: &str, close: &str| -> &str {
            let a = xml.find(open).map_or(xml.len(), |a| a + open.len());
            let b = xml[a..].find(close).map_or(xml.len(), |b| a + b);
            &xml[a..b]
        };
        let bad_array = |t: &str| RenderError::bad(path, format!("unreadable array: {t}"));
        let arrays = tags(section("<PointData", "</PointData>"), "DataArray")
            .map(|t| declared(t).ok_or_else(|| bad_array(t)))
            .collect::<Result<Vec<_>, _>>()?;
        let positions = tags(section("<Points>", "</Points>"), "DataArray")
            .next()
            .and_then(declared)
            .ok_or_else(|| RenderError::bad(path, "no Points array"))?;
        Ok(Self {
            path: path.to_path_buf(),
            file,
            points,
            data_start,
            arrays,
            positions,
        })
    }

    /// Particles in the frame.
    pub fn len(&self) -> usize {
        self.points
    }

    /// Whether the frame has no particle.
    pub fn is_empty(&self) -> bool {
        self.points == 0
    }

    /// Whether the frame has the array `name`.
    pub fn has(&self, name: &str) -> bool {
        self.arrays.iter().any(|a| a.name == name)
    }

    /// The names of the point arrays.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.arrays.iter().map(|a| a.name.as_str())
    }

    /// The point arrays' names and components per point.
    pub fn arrays(&self) -> Vec<(String, usize)> {
        self.arrays
            .iter()
            .map(|a| (a.name.clone(), a.components))
            .collect()
    }

    /// The whole array `name` (or the points' positions for `None`), as f64, component
    /// after component of each point; its components per point first.
    pub fn values(&mut self, name: Option<&str>) -> Result<(usize, Vec<f64>), RenderError> {
        let a = match name {
            None => self.positions.clone(),
            Some(name) => match self.arrays.iter().find(|a| a.name == name) {
                Some(a) => a.clone(),
                None => {
                    return Err(RenderError::bad(
                        &self.path,
                        format!("the frame has no array `{name}`"),
                    ));
                }
            },
        };
        let mut buf = Vec::new();
        self.block(&a, &mut buf)?;
        let int = a.kind == "Int32";
        let values = buf
            .chunks_exact(4)
            .map(|b| {
                let b: [u8; 4] = b.try_into().expect("4 bytes");
                if int {
                    f64::from(i32::from_le_bytes(b))
                } else {
                    f64::from(f32::from_le_bytes(b))
                }
            })
            .collect();
        Ok((a.components, values))
    }

    /// The bytes of array `a`, after checking its length against the point count.
    fn block(&mut self, a: &Declared, buf: &mut Vec<u8>) -> Result<(), RenderError> {
        let width = match a.kind.as_str() {
            "Float32" | "Int32" => 4,
            other => {
                return Err(RenderError::bad(
                    &self.path,
                    format!("array `{}` is {other}, not Float32 or Int32", a.name),
                ));
            }
        };
        let expected = (self.points * a.components * width) as u64;
        let path = self.path.clone();
        let io = |e| RenderError::read(&path, e);
        self.file
            .seek(SeekFrom::Start(self.data_start + a.offset))
            .map_err(io)?;
        let mut len = [0u8; 8];
        self.file.read_exact(&mut len).map_err(io)?;
        if u64::from_le_bytes(len) != expected {
            return Err(RenderError::bad(
                &self.path,
                format!(
                    "array `{}` has {} bytes, not the {expected} of {} points",
                    a.name,
                    u64::from_le_bytes(len),
                    self.points
                ),
            ));
        }
        buf.resize(expected as usize, 0);
        self.file.read_exact(buf).map_err(io)
    }

    /// The positions, as (x, y).
    pub fn positions(&mut self, out: &mut Vec<[f32; 2]>) -> Result<(), RenderError> {
        let a = self.positions.clone();
        let mut buf = Vec::new();
        self.block(&a, &mut buf)?;
        out.clear();
        out.extend(buf.chunks_exact(4 * a.components).map(|p| {
            let c = |k: usize| f32::from_le_bytes(p[4 * k..4 * k + 4].try_into().unwrap());
            [c(0), c(1)]
        }));
        Ok(())
    }

    /// The values of `field`, one per particle.
    pub fn field(&mut self, field: Field, out: &mut Vec<f32>) -> Result<(), RenderError> {
        let (name, component) = field.array();
        if !self.has(name) {
            return Err(RenderError::MissingField {
                field: field.name(),
                path: self.path.clone(),
                written: self.names().map(str::to_string).collect(),
            });
        }
        self.component(name, component, out)
    }

    /// Component `component` of the array `name`, one per particle.
    pub fn component(
        &mut self,
        name: &str,
        component: usize,
        out: &mut Vec<f32>,
    ) -> Result<(), RenderError> {
        let Some(a) = self.arrays.iter().find(|a| a.name == name).cloned() else {
            return Err(RenderError::bad(
                &self.path,
                format!("the frame has no array `{name}`"),
            ));
        };
        if component >= a.components {
            return Err(RenderError::bad(
                &self.path,
                format!("array `{name}` has {} components", a.components),
            ));
        }
        let mut buf = Vec::new();
        self.block(&a, &mut buf)?;
        let int = a.kind == "Int32";
        out.clear();
        out.extend(buf.chunks_exact(4 * a.components).map(|p| {
            let b: [u8; 4] = p[4 * component..4 * component + 4].try_into().unwrap();
            if int {
                i32::from_le_bytes(b) as f32
            } else {
                f32::from_le_bytes(b)
            }
        }));
        Ok(())
    }

    /// The velocities, as (u, v).
    pub fn velocities(&mut self, out: &mut Vec<[f32; 2]>) -> Result<(), RenderError> {
        let (mut u, mut v) = (Vec::new(), Vec::new());
        self.component("velocity", 0, &mut u)?;
        self.component("velocity", 1, &mut v)?;
        out.clear();
        out.extend(u.into_iter().zip(v).map(|(u, v)| [u, v]));
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attributes_and_tags_are_found() {
        let xml =
            r#"<a><DataSet timestep="0.5" file="f/x.vtu"/><DataSet timestep="1" file="y"/></a>"#;
        let t: Vec<_> = tags(xml, "DataSet").collect();
        assert_eq!(t.len(), 2);
        assert_eq!(attr(t[0], "timestep"), Some("0.5"));
        assert_eq!(attr(t[1], "file"), Some("y"));
        assert_eq!(attr(t[1], "offset"), None);
    }
}
