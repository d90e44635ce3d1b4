//! `sphfsi render`: a run's frames as pictures.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[allow(clippy::too_many_arguments)]
pub fn cmd_render(
    dir: &Path,
    field: &str,
    every: usize,
    size: &str,
    range: Option<&str>,
    (gif, fps): (bool, f64),
    out: Option<PathBuf>,
    (arrows, streamlines): (bool, bool),
) -> ExitCode {
    use sphfsi::render;
    let opts = (|| {
        Ok::<_, render::RenderError>(render::Options {
            field: render::Field::parse(field)?,
            every,
            size: render::parse_size(size)?,
            range: range.map(render::parse_range).transpose()?,
            gif,
            fps,
            out,
            arrows,
            streamlines,
        })
    })();
    match opts.and_then(|o| render::render(dir, &o)) {
        Ok(r) => {
            println!(
                "{} pictures of {} in [{}, {}] {} in {}",
                r.frames.len(),
                r.field.name(),
                r.range[0],
                r.range[1],
                r.units,
                r.out.display()
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
