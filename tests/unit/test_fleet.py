"""Eq. 7 setup delays against the worked examples of §3.2, and the fleet's input checks."""

import pytest
from helpers import MINUTE
from uavcoverage.plugin.core.errors import PlanningError
from uavcoverage.plugin.core.mission.fleet import Fleet, Uav


def test_two_operators_prepare_uavs_in_pairs():
    # §3.2, second example: M = 5, O = 2, t_s = 10 min → d = 10, 10, 20, 20, 30 min
    fleet = Fleet.uniform(5, 15.0, 30 * MINUTE, operators=2, setup_time_s=10 * MINUTE)
    assert [fleet.setup_delay(k) / MINUTE for k in range(1, 6)] == [10, 10, 20, 20, 30]


def test_one_operator_makes_the_delay_cumulative():
    # §3.2, first example: M = 3, O = 1, t_s = 10 min → d = 10, 20, 30 min
    fleet = Fleet.uniform(3, 15.0, 30 * MINUTE, operators=1, setup_time_s=10 * MINUTE)
    assert [fleet.setup_delay(k) / MINUTE for k in range(1, 4)] == [10, 20, 30]


def test_one_operator_per_uav_gives_every_uav_the_same_delay():
    # §3.2, third example: O = M → ceil(k/O) = 1 for every k
    fleet = Fleet.uniform(4, 15.0, 30 * MINUTE, operators=4, setup_time_s=10 * MINUTE)
    assert [fleet.setup_delay(k) for k in range(1, 5)] == [10 * MINUTE] * 4


def test_uniform_fleet_names_uavs_in_launch_order():
    fleet = Fleet.uniform(3, 12.0, 900.0, 1, 0.0)
    assert fleet.size == 3
    assert [uav.name for uav in fleet.uavs] == ["UAV 1", "UAV 2", "UAV 3"]
    assert all(uav.speed_ms == 12.0 and uav.max_flight_s == 900.0 for uav in fleet.uavs)


@pytest.mark.parametrize(("make", "parameter"), [
    (lambda: Fleet.uniform(0, 15.0, 1800.0, 1, 600.0), "MAX_UAVS"),
    (lambda: Fleet((), 1, 600.0), "MAX_UAVS"),
    (lambda: Fleet.uniform(3, 15.0, 1800.0, 0, 600.0), "OPERATORS"),
    (lambda: Fleet.uniform(3, 15.0, 1800.0, 1, -1.0), "SETUP_TIME"),
    (lambda: Fleet.uniform(3, 15.0, 1800.0, 1, float("nan")), "SETUP_TIME"),
    (lambda: Fleet.uniform(3, 0.0, 1800.0, 1, 600.0), "SPEED"),
    (lambda: Fleet.uniform(3, -2.0, 1800.0, 1, 600.0), "SPEED"),
    (lambda: Fleet((Uav("A", 15.0, 1800.0), Uav("B", 15.0, 0.0)), 1, 600.0), "MAX_FLIGHT_TIME"),
])
def test_bad_fleet_input_names_the_parameter(make, parameter):
    with pytest.raises(PlanningError) as caught:
        make()
    assert caught.value.parameter == parameter
    assert str(caught.value)
