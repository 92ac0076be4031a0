"""Rule run_config: the run's configuration as the workflow saw it (config.yaml, the --configfile files merged
over it, the schema's defaults filled in), beside the report, which shows its hash and a copy."""

import yaml
from _helpers import run

from wpfts.files import atomic_path


def main(snakemake, log):
    text = (
        f"# configuration of run '{snakemake.params.config['run']['name']}' as the workflow saw it: config.yaml "
        "with the --configfile files merged over it and the schema's defaults filled in\n"
    )
    text += yaml.safe_dump(snakemake.params.config, sort_keys=False, allow_unicode=True)
    with atomic_path(snakemake.output[0]) as tmp:
        tmp.write_text(text)
    log.info("wrote %s (%d lines)", snakemake.output[0], text.count("\n"))


run(snakemake, main)  # noqa: F821
