//! Reads back a fluid frame (`.vtu`, XML header and raw appended data) as ParaView would:
//! every array the header declares must have its full length at its offset, the points
//! must be finite, and the file must close after the last array.

/// Checks a frame's bytes; the number of points, or what is wrong.
pub fn check(bytes: &[u8]) -> Result<usize, String> {
    let marker = b"<AppendedData encoding=\"raw\">\n_";
    let start = bytes
        .windows(marker.len())
        .position(|w| w == marker)
        .ok_or("no appended data")?
        + marker.len();
    let header = std::str::from_utf8(&bytes[..start]).map_err(|_| "header is not UTF-8")?;
    let n: usize = attr(header, "NumberOfPoints").ok_or("no NumberOfPoints")?;
    let mut end = start;
    for line in header.lines().filter(|l| l.contains("<DataArray")) {
        let size = match quoted(line, "type").ok_or("array without type")? {
            "Float32" | "Int32" => 4,
            "Float64" => 8,
            "UInt8" => 1,
            t => return Err(format!("unknown type {t}")),
        };
        let comps: usize = attr(line, "NumberOfComponents").unwrap_or(1);
        let offset: usize = attr(line, "offset").ok_or("array without offset")?;
        let at = start + offset;
        let count = bytes
            .get(at..at + 8)
            .ok_or_else(|| format!("array at {offset} past the end of the file"))?;
        let count = u64::from_le_bytes(count.try_into().unwrap()) as usize;
        if count != n * comps * size {
            return Err(format!(
                "array at {offset} holds {count} bytes, not {}",
                n * comps * size
            ));
        }
        let data = bytes
            .get(at + 8..at + 8 + count)
            .ok_or_else(|| format!("array at {offset} cut short"))?;
        if header[..header.find(line).unwrap()].ends_with("<Points>\n") {
            let finite = data
                .chunks_exact(4)
                .all(|c| f32::from_le_bytes(c.try_into().unwrap()).is_finite());
            if !finite {
                return Err("a point is not finite".into());
            }
        }
        end = end.max(at + 8 + count);
    }
    if &bytes[end..] != b"\n  </AppendedData>\n</VTKFile>\n" {
        return Err(format!(
            "{} bytes after the last array are not the closing tags",
            bytes.len() - end
        ));
    }
    Ok(n)
}

fn quoted<'a>(s: &'a str, key: &str) -> Option<&'a str> {
    let pat = format!(" {key}=\"");
    let i = s.find(&pat)? + pat.len();
    let j = s[i..].find('"')?;
    Some(&s[i..i + j])
}

fn attr<T: std::str::FromStr>(s: &str, key: &str) -> Option<T> {
    quoted(s, key)?.parse().ok()
}

/// The points of a `.vtu` file, read with vtkio (as a reader of the format would).
#[allow(dead_code)]
pub fn read_points(path: &std::path::Path) -> Vec<[f64; 3]> {
    use vtkio::model::{DataSet, Piece};
    let vtk = vtkio::Vtk::import(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let DataSet::UnstructuredGrid { pieces, .. } = vtk.data else {
        panic!("{} is not an unstructured grid", path.display());
    };
    let Some(Piece::Inline(piece)) = pieces.into_iter().next() else {
        panic!("{} holds no inline piece", path.display());
    };
    let xyz: Vec<f64> = piece.points.cast_into().expect("numeric points");
    xyz.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect()
}
