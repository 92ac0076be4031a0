"""Where a workflow run's job time went, from its job logs (issue 22): per rule the number of jobs, the
process start and imports, the rule's work, and inside it the integrations (the track run's, the
deceleration run's, the rigid-flexible run's wall time as each job logs it); then the share of the job-time
sum that is not integration.

    .venv/bin/python bench/job_sums.py logs/<run>      # e.g. logs/S1002_60E2 after `make run`

Each job log ends with "job time: A s process start and imports, B s the rule's work"
(``scripts/_helpers.py``). Jobs without that line (failed, or not run by a rule script) are counted apart.
"""

import re
import sys
from collections import defaultdict
from pathlib import Path

JOB = re.compile(r"job time: ([\d.]+) s process start and imports, ([\d.]+) s the rule's work")
INTEGRATION = {
    "track_run": re.compile(r"simulated in ([\d.]+) s wall"),
    "critical_speed": re.compile(r"; ([\d.]+) s wall$", re.M),
    "rd": re.compile(r"run ([\d.]+) s wall"),
}


def main(root: Path):
    sums = defaultdict(lambda: [0, 0.0, 0.0, 0.0])  # jobs, start, work, integration
    other = defaultdict(int)
    for log in sorted(root.rglob("*.log")):
        parts = log.relative_to(root).parts
        rule = parts[0] if len(parts) > 1 else log.stem  # a rule with one job logs to <rule>.log
        text = log.read_text(errors="replace")
        m = JOB.search(text)
        if not m:
            other[rule] += 1
            continue
        s = sums[rule]
        s[0] += 1
        s[1] += float(m.group(1))
        s[2] += float(m.group(2))
        pat = INTEGRATION.get(rule)
        if pat and (i := pat.findall(text)):
            s[3] += float(i[-1])
    print("| rule | jobs | start and imports s | work s | of it integration s |")
    print("|---|---|---|---|---|")
    tot = [0, 0.0, 0.0, 0.0]
    for rule, s in sorted(sums.items(), key=lambda kv: -(kv[1][1] + kv[1][2])):
        print(f"| {rule} | {s[0]} | {s[1]:.0f} | {s[2]:.0f} | {s[3]:.0f} |")
        tot = [a + b for a, b in zip(tot, s)]
    print(f"| **all** | {tot[0]} | {tot[1]:.0f} | {tot[2]:.0f} | {tot[3]:.0f} |")
    job = tot[1] + tot[2]
    print(
        f"\njob-time sum {job:.0f} s; integration {tot[3]:.0f} s; not integration {job - tot[3]:.0f} s = "
        f"{(1 - tot[3] / job) * 100:.0f} %" + (f"; logs without a job-time line: {dict(other)}" if other else "")
    )


if __name__ == "__main__":
    main(Path(sys.argv[1]))
