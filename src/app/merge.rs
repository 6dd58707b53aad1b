//! `fvk-sce merge`: checkpoints of the same configuration from separate jobs combined into one,
//! written, and read as `simulate`'s result or, for a sampler, as `sample`'s.

use super::ensemble::read_checkpoint;
use crate::cli::MergeArgs;
use fvk_sce::error::Param;
use fvk_sce::output::write_file;
use fvk_sce::Result;

pub(crate) fn merge(a: MergeArgs) -> Result<()> {
    use fvk_sce::analysis::simulation::SimResult;
    let parts = a
        .inputs
        .iter()
        .map(|p| Ok((p.display().to_string(), read_checkpoint(Param::Inputs, p)?)))
        .collect::<Result<Vec<_>>>()?;
    let ck = fvk_sce::langevin::checkpoint::merge_named(parts)?;
    write_file(
        &a.out,
        &serde_json::to_string(&ck).expect("checkpoints serialise"),
    )?;
    if ck.config.integrator.sampler() {
        return super::sample::merged(&ck, a.output.json);
    }
    let r = SimResult::from_checkpoint(&ck, f64::NAN)?;
    super::simulate::print_sim(&r, a.output.json);
    Ok(())
}
