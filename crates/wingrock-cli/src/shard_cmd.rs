//! `wingrock sweep CASE --shard K/N --out DIR` and `wingrock merge DIR... --out DIR`
//! (docs/cluster.md). The partition and the join are `wingrock_sweep::shard`; this module
//! writes and reads the shard files.
//!
//! A shard file `shard-K-of-N.msgpack` holds the case file's text (so that the merge parses the
//! very case the shards ran, and can check that they all ran the same one), the case file's
//! path (where a `geometry.avl` is resolved) and the shard's results, in MessagePack with named
//! fields (rmp-serde): every f64 is stored as its 8 bytes, NaN and infinities included (JSON has
//! neither), and serde's tagged enums read back, so the merged result equals the single run's bit
//! for bit. TOML would be exact too, but reading 10⁴ points of it took 1.5 s (docs/cluster.md).

use crate::output::Report;
use crate::sweep_cmd::{check_out_dir, finish, progress};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use wingrock_case::SweepCase;
use wingrock_sweep::{Shard, ShardResult, merge, run_shard};

/// Largest shard file read, MiB: a 10⁵-point sweep with full iteration histories is far below.
const MAX_SHARD_FILE_MIB: u64 = 1024;

#[derive(Serialize, Deserialize)]
struct ShardFile {
    /// The format, for readers of the future.
    format: String,
    case_path: String,
    case_text: String,
    result: ShardResult,
}

const FORMAT: &str = "wingrock sweep shard 1";

/// `K/N` with 1 <= K <= N.
pub fn parse_shard(s: &str) -> Result<Shard, String> {
    let bad = || format!("invalid --shard = \"{s}\": expected K/N with whole numbers 1 <= K <= N (e.g. 3/8)");
    let (k, n) = s.split_once('/').ok_or_else(bad)?;
    let (k, n): (usize, usize) = (
        k.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    Shard::new(k, n).map_err(|e| format!("invalid --shard = \"{s}\": {e}"))
}

fn shard_name(s: Shard) -> String {
    format!("shard-{}-of-{}.msgpack", s.index(), s.count())
}

/// `wingrock sweep CASE --shard K/N --out DIR`: compute the share, write `DIR/shard-K-of-N.msgpack`.
pub fn sweep_shard(path: &Path, shard: &str, out: &Path) -> Result<Report, String> {
    let shard = parse_shard(shard)?;
    let source = crate::case::CaseSource::read(path)?;
    if let Some(us) =
        wingrock_case::UnsteadySweep::detect(&source.text).map_err(|e| format!("{}: {e}", path.display()))?
    {
        return crate::identify_cmd::unsteady_shard(path, &source.text, &us, shard, out);
    }
    let case = crate::case::load(&source, SweepCase::parse, |c| &c.notes)?;
    let text = source.text;
    check_out_dir(out)?;
    let result = run_shard(&case.spec, shard, progress()?.as_ref()).map_err(|e| format!("{}: {e}", path.display()))?;
    let (points, onsets) = (result.points.len(), result.onsets.len());
    let file = ShardFile {
        format: FORMAT.into(),
        case_path: std::path::absolute(path)
            .unwrap_or_else(|_| path.to_path_buf())
            .to_string_lossy()
            .into_owned(),
        case_text: text,
        result,
    };
    let bytes = rmp_serde::to_vec_named(&file).map_err(|e| format!("cannot write shard {}: {e}", shard_name(shard)))?;
    let p = out.join(shard_name(shard));
    std::fs::write(&p, bytes).map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    Ok(Report::text(format!(
        "shard {}/{}: {points} points and {onsets} onset searches of {}; wrote {}\n",
        shard.index(),
        shard.count(),
        path.display(),
        p.display()
    )))
}

fn read_shard(p: &Path) -> Result<ShardFile, String> {
    use std::io::Read;
    let f = std::fs::File::open(p).map_err(|e| format!("cannot read shard {}: {e}", p.display()))?;
    let mut bytes = Vec::new();
    f.take((MAX_SHARD_FILE_MIB << 20) + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("cannot read shard {}: {e}", p.display()))?;
    if bytes.len() as u64 > MAX_SHARD_FILE_MIB << 20 {
        return Err(format!(
            "cannot read shard {}: larger than {MAX_SHARD_FILE_MIB} MiB",
            p.display()
        ));
    }
    let file: ShardFile = rmp_serde::from_slice(&bytes)
        .map_err(|e| format!("cannot read shard {}: not a wingrock shard file ({e})", p.display()))?;
    if file.format != FORMAT {
        return Err(format!(
            "cannot read shard {}: format = \"{}\": expected \"{FORMAT}\"",
            p.display(),
            file.format
        ));
    }
    Ok(file)
}

/// `wingrock merge DIR... --out DIR`: join every `shard-*.msgpack` of the directories into the
/// outputs of the single run.
pub fn merge_dirs(dirs: &[PathBuf], out: Option<&Path>, json: bool, csv_out: bool) -> Result<Report, String> {
    let mut files = Vec::new();
    for d in dirs {
        let entries = std::fs::read_dir(d).map_err(|e| format!("cannot read directory {}: {e}", d.display()))?;
        let mut here: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                p.file_name().and_then(|n| n.to_str()).is_some_and(|n| {
                    n.starts_with("shard-") && (n.ends_with(".msgpack") || n.ends_with(".unsteady.json"))
                })
            })
            .collect();
        if here.is_empty() {
            return Err(format!(
                "{}: no shard-K-of-N.msgpack file: expected the --out directory of `wingrock sweep --shard`",
                d.display()
            ));
        }
        here.sort();
        files.extend(here);
    }
    let unsteady = |p: &PathBuf| p.to_string_lossy().ends_with(".unsteady.json");
    if files.iter().any(unsteady) {
        if !files.iter().all(unsteady) {
            return Err("the directories mix shares of an unsteady sweep with shares of another sweep: expected the shards of one sweep".into());
        }
        return crate::identify_cmd::unsteady_merge(&files, out, json, csv_out);
    }
    if let Some(dir) = out {
        check_out_dir(dir)?;
    }
    let shards: Vec<ShardFile> = {
        use rayon::prelude::*;
        files.par_iter().map(|p| read_shard(p)).collect::<Result<_, _>>()?
    };
    let first = &shards[0];
    if let Some((k, _)) = shards.iter().enumerate().find(|(_, s)| s.case_text != first.case_text) {
        return Err(format!(
            "{} and {} come from different case files: expected the shards of one sweep",
            files[0].display(),
            files[k].display()
        ));
    }
    let path = PathBuf::from(&first.case_path);
    let stem = crate::case::stem(&path);
    let case = crate::case::with_case_dir(&path, || SweepCase::parse(&first.case_text, &stem))
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let results = shards.into_iter().map(|s| s.result).collect();
    let result = merge(&case.spec, results, progress()?.as_ref()).map_err(|e| format!("{}: {e}", path.display()))?;
    finish(&path.display().to_string(), &case, &result, out, json, csv_out)
}
