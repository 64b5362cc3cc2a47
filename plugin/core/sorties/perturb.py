"""Ruin and recreate for plans of sorties: the kick that takes the local search (:mod:`.search`) out of a
local optimum.

Ruin: the last sortie of the UAV that lands last and of one other UAV chosen at random are taken out whole,
and a few rows of other sorties chosen at random. Recreate: the rows taken out, in random order, each go
where the plan lands soonest — into any sortie (its best place and direction, within its battery) or as a
new last sortie of any UAV that has a battery left. The random choices come from the caller's seeded
generator, so a seed gives the same kicks.
"""
from __future__ import annotations

import random

from .search import SortieCosts, SortiePlan, _better, _renumbered, canonical_slots

RANDOM_ROWS = 3


class RuinRecreate:
    def __init__(self, costs: SortieCosts, rng: random.Random):
        self.costs, self.rng = costs, rng

    def kick(self, plan: SortiePlan, critical: int) -> SortiePlan | None:
        """A new plan from ``plan`` (module docstring); None when a row fits nowhere."""
        new = plan.copy()
        removed: list[int] = []
        others = [slot for slot in new.sorties if slot != critical]
        for slot in [critical, *self.rng.sample(others, min(1, len(others)))]:
            removed += [row for row, _ in new.sorties[slot][-1]]
            self._drop(new, slot, len(new.sorties[slot]) - 1)
        for _ in range(RANDOM_ROWS):
            if not new.sorties:
                break
            slot = self.rng.choice(sorted(new.sorties))
            index = self.rng.randrange(len(new.sorties[slot]))
            passes = new.sorties[slot][index]
            position = self.rng.randrange(len(passes))
            removed.append(passes[position][0])
            rest = passes[:position] + passes[position + 1:]
            if rest:
                new.sorties[slot][index] = rest
            else:
                self._drop(new, slot, index)
        self.rng.shuffle(removed)
        for row in removed:
            placed = self._best_place(new, row)
            if placed is None:
                return None
            new = placed
        return new

    @staticmethod
    def _drop(plan: SortiePlan, slot: int, index: int) -> None:
        count = len(plan.sorties[slot])
        del plan.sorties[slot][index]
        plan.order = _renumbered(plan.order, slot, count)
        if not plan.sorties[slot]:
            del plan.sorties[slot]

    def _best_place(self, plan: SortiePlan, row: int) -> SortiePlan | None:
        costs, best, best_key = self.costs, None, None
        for slot in canonical_slots(costs.fleet):
            sorties = plan.sorties.get(slot, [])
            limit = costs.fleet.max_sorties(slot)
            targets = list(enumerate(sorties))
            if limit is None or len(sorties) < limit:
                targets.append((len(sorties), []))
            for index, passes in targets:
                flight, grown = costs.insertion(slot, passes, row)
                if flight > costs.cap(slot):
                    continue
                trial = plan.copy()
                if index == len(sorties):
                    costs.add_sortie(trial, slot, grown)
                else:
                    trial.sorties[slot][index] = grown
                key = costs.key(trial)
                if best_key is None or _better(key, best_key):
                    best, best_key = trial, key
        return best
