"""The step guard of the vehicle runs: a run whose step is in doubt is run again at a finer one, in one place
for every run that takes it (the wear loop's states, :mod:`wpfts.wear.run`; the objectives' track runs, rule
``track_run``).

A run's step is in doubt when it derails or diverges, when it is refused before it starts as too large for the
creep forces at the centred position (:class:`wpfts.errors.StepTooLarge`), or when its creep forces' λ·dt over
the run (:mod:`wpfts.vehicle.step_limit`, ``creep_step_p999``) is above the step limit: then its result depends
on the step (docs/model.md §15). :func:`run_refined` halves the step until the doubt is gone and says which step
it took; :func:`first_step` starts a run at the step its predecessor (a similar state) needed.
"""

from __future__ import annotations

import numpy as np

from wpfts.errors import StepTooLarge
from wpfts.vehicle.step_limit import CREEP_STEP_QUANTILE, STEP_LIMIT, creep_steps

#: the finest step a run is refined to when it derails, diverges or is suspect (:func:`run_refined`; the step
#: tight curves with flange contact need with the default creep law, docs/model.md §15)
FINEST_STEP_S = 1.25e-4


class CreepWatch:
    """A run's ``stop`` callback (:meth:`wpfts.vehicle.simulate.Simulation.run`) that ends the run of ``sim`` as
    soon as its creep check is certain to fail: once more samples are above ``limit`` than the 99.9th
    percentile of the whole run (``creep_step_p999``, at most ``sim.planned_records`` samples) can have above
    its value, that percentile is above ``limit`` whatever the rest of the run does. ``bound`` is then a lower
    bound of it; ``then`` (another stop callback, or None) is asked first."""

    def __init__(self, sim, limit: float, then=None):
        self.sim, self.limit, self.then = sim, limit, then
        self.done, self.above, self.bound = 0, [], None

    def __call__(self, res):
        if self.then is not None and (why := self.then(res)):
            return why
        s = creep_steps(res, self.sim.model, self.sim.wrt, self.sim.settings, start=self.done)
        self.done = res.rec.shape[0]
        self.above.append(s[s > self.limit])
        # the percentile's sample (numpy's linear rule) is the m-th largest of n, and m grows with n: at the
        # bound of n the m-th largest sample so far is at most the whole run's
        n = self.sim.planned_records
        m = n - int(np.floor((n - 1) * CREEP_STEP_QUANTILE))
        above = np.concatenate(self.above)
        if above.size < m:
            return None
        self.bound = float(np.partition(above, above.size - m)[above.size - m])
        return (
            f"stopped at t = {res.t[-1]:.2f} s: the creep forces' λ·dt already exceeds {self.limit:g} at {above.size}"
            f" samples, more than 0.1 % of the run's {n}"
        )


def run_refined(
    prepare,
    dt: float,
    log=print,
    finest: float = FINEST_STEP_S,
    suspect=None,
    run_kw=None,
    finished=("ok",),
    limit: float = STEP_LIMIT,
):
    """``prepare(dt).run(**run_kw)``, repeated at a finer step, down to ``finest``, where its step is in doubt
    (``prepare(dt)`` may also be the run itself, a callable of no argument; ``finished``: the statuses of a run
    that ended as it should, whose creep step is then checked against ``limit``):

    * the run derails or diverges, its step is refused before it starts as too large for the state's creep
      forces at the centred position (:class:`StepTooLarge`), or ``suspect(run)`` gives a reason: again at half
      the step, and the first finer step whose run passes is halved once more and that run is taken (a step
      that only just runs is not to be trusted: a flange-wearing state of docs/model.md §18 derailed at 1 ms
      and ran at 0.5 ms with a ΣY RMS of 48 kN, at 0.25 ms with 4.9 kN);
    * the creep forces' λ·dt over the run, from the patches it had, is above ``limit`` (1) for more than
      0.1 % of its samples (``creep_step_p999``, :mod:`wpfts.vehicle.step_limit`; a worn flank in flange
      contact: R3 of docs/model.md §18 at 3000 km ran at 1 ms with 2.71 and wore its flange 14 % slower than at
      0.25 ms): again at the step that brings it to 1 (halved as often as needed), taken as it is. A run that
      would be refined then ends as soon as that is certain (:class:`CreepWatch`, a ``stop`` callback put before
      any in ``run_kw``); its lower bound of the figure sets the next step.

    Returns (run result, the step it took, the doubt of that run: None, or the reason that held at the finest
    step); a step still refused at ``finest`` raises its :class:`StepTooLarge`."""

    def attempt(dt, refined_on_doubt=True):
        """(run or refusal, reason to doubt it or None, the factor the next step divides by, margin needed); a
        run that is to be refined where in doubt (and can be) stops as soon as its creep check is certain to fail
        (:class:`CreepWatch`): only a run that is taken must run to its end"""
        watch = None
        try:
            job = prepare(dt)
            if callable(job):
                res = job()
            else:
                kw = dict(run_kw or {})
                if refined_on_doubt and finer(dt, 2.0) is not None:
                    kw["stop"] = watch = CreepWatch(job, limit, kw.get("stop"))
                res = job.run(**kw)
        except StepTooLarge as e:
            return e, f"refused ({e})", 2.0, True
        if res.status in ("derailed", "diverged"):
            return res, f"{res.status} ({res.reason})", 2.0, True
        if watch is not None and watch.bound is not None:
            why = f"the creep forces' λ·dt is at least {watch.bound:.2f} over 0.1 % of the run ({res.reason})"
            return res, why, 2.0 ** np.ceil(np.log2(watch.bound / limit)), False
        if res.status not in finished:
            return res, None, 2.0, False
        creep = res.meta.get("creep_step_p999", 0.0)
        if creep > limit:
            why = f"the creep forces' λ·dt is {creep:.2f} over 0.1 % of the run (step limit {limit:g})"
            return res, why, 2.0 ** np.ceil(np.log2(creep / limit)), False
        return res, (suspect(res) if suspect is not None else None), 2.0, True

    def finer(dt, factor):
        return max(dt / factor, finest) if dt / 2 >= finest * (1 - 1e-9) else None

    res, why, factor, margin = attempt(dt)
    while why and (nxt := finer(dt, factor)) is not None:
        log(f"the run at a step of {dt:g} s: {why}; again at {nxt:g} s")
        dt = nxt
        res, why, next_factor, next_margin = attempt(dt)
        if not why:
            if margin and dt / 2 >= finest * (1 - 1e-9):  # a step that only just passes: once more at half of it
                log(f"the run at {dt:g} s passes; taken at {dt / 2:g} s")
                dt /= 2
                res, why, _, _ = attempt(dt, refined_on_doubt=False)
            break
        factor, margin = next_factor, next_margin
    if isinstance(res, StepTooLarge):
        raise res
    return res, dt, why


def first_step(base_dt: float, previous: dict | None, finest: float = FINEST_STEP_S) -> float:
    """The step a state's run starts at: the loop's ``base_dt``, or, after a state (its row ``previous``:
    ``run_dt_s``, ``creep_step_p999``) whose creep forces were too stiff for it, the halving of ``base_dt`` that
    the previous state's creep rate allows. The profile moves by 0.1 mm a step, its creep rate with it: a
    flange-wearing loop would otherwise run nearly every state at the base step first only to refine it."""
    p, dt = (previous or {}).get("creep_step_p999", np.nan), (previous or {}).get("run_dt_s", np.nan)
    at_base = p / dt * base_dt if p > 0 and dt > 0 else 0.0  # the previous state's λ·dt at the base step
    if not at_base > STEP_LIMIT:
        return base_dt
    return max(base_dt / 2.0 ** np.ceil(np.log2(at_base / STEP_LIMIT)), finest)
