"""The config schema: unknown names, types, lengths, ranges, defaults, run bounds."""

from __future__ import annotations

import copy
import tomllib

import pytest

from nnosc.runtime import config
from nnosc.runtime.config import SCHEMA, ConfigError


@pytest.fixture
def shipped() -> dict:
    return tomllib.loads(config.DEFAULT.read_text())


def test_shipped_config_is_valid_and_fully_described(shipped):
    cfg = config.load()
    assert set(cfg) == set(SCHEMA)
    for section, keys in SCHEMA.items():
        assert set(cfg[section]) == set(keys), section
    # every key the shipped file sets is in the schema (no silent extras)
    for section, body in shipped.items():
        assert set(body) <= set(SCHEMA[section])


def test_defaults_filled_in(shipped):
    for section, key in (("simulation", "log_every"), ("simulation", "encoder_counts_per_motor_rev"),
                         ("trajectory", "plane"), ("nn", "seed"), ("robot", "name")):
        del shipped[section][key]
    assert "init_v_std_velocity" not in shipped["nn"]
    config.validate(shipped)
    assert shipped["simulation"]["log_every"] == 1
    assert shipped["simulation"]["encoder_counts_per_motor_rev"] == 0
    assert shipped["trajectory"]["plane"] == "xy"
    assert shipped["nn"]["seed"] == 0
    assert shipped["nn"]["init_v_std_velocity"] == shipped["nn"]["init_v_std"]  # default: the key it follows
    assert shipped["robot"]["name"] == "puma560"


def test_optional_sections_may_be_absent(shipped):
    del shipped["robot"], shipped["pd"]
    config.validate(shipped)
    assert shipped["pd"] == {} and shipped["robot"] == {"name": "puma560"}


def test_given_values_are_kept(shipped):
    shipped["nn"]["init_v_std_velocity"] = 2.5
    before = copy.deepcopy(shipped)
    config.validate(shipped)
    assert shipped == before


@pytest.mark.parametrize("over, message", [
    # unknown names, with the closest valid one
    ({"nn": {"F_MM": [1.0] * 6}}, r"^unknown key \[nn\] F_MM \(did you mean F_M\?\)$"),
    ({"nn": {"f_m": [1.0] * 6}}, r"unknown key \[nn\] f_m \(did you mean F_M\?\)"),
    ({"nn": {"k_v": [1.0] * 6}}, r"unknown key \[nn\] k_v \(did you mean \[gains\] k_v\?\)"),
    ({"nn": {"nosuch": 1}}, r"unknown key \[nn\] nosuch \(valid keys: lambda_2, i_d, .*seed\)"),
    ({"gain": {"k_v": [1.0] * 6}}, r"unknown section \[gain\] \(did you mean \[gains\]\?\)"),
    ({"nosuch": {"key": 1}}, r"unknown section \[nosuch\] \(sections: robot, simulation, .*pd\)"),
    ({"pd": {"k_p": 1}}, r"unknown key \[pd\] k_p \(valid keys: none\)"),
    ({"simulation": {"log_evry": 2}, "trajectory": {"radus": 0.1}},
     r"unknown key \[simulation\] log_evry \(did you mean log_every\?\); unknown key \[trajectory\] radus"),
    # types
    ({"trajectory": {"radius": "big"}}, r"\[trajectory\] radius is not a number: 'big'"),
    ({"trajectory": {"radius": True}}, r"\[trajectory\] radius is not a number"),
    ({"trajectory": {"periods": 2.0}}, r"\[trajectory\] periods must be a positive integer: 2\.0"),
    ({"trajectory": {"plane": 1}}, r"\[trajectory\] plane must be a string"),
    ({"gains": {"k_v": 80.0}}, r"\[gains\] k_v must be a list of 6 numbers \[N s/m, N m s/rad\], got 80\.0"),
    ({"gains": {"k_v": [80.0] * 5 + ["x"]}}, r"\[gains\] k_v must be a list of 6 numbers .*entry 6 is 'x'"),
    ({"simulation": [1, 2]}, r"\[simulation\] must be a table"),
    # lengths
    ({"gains": {"lambda_1": [1.0, 2.0]}}, r"\[gains\] lambda_1 must have 6 entries, has 2"),
    ({"trajectory": {"center_q": [0.0] * 7}}, r"\[trajectory\] center_q must have 6 entries, has 7"),
    # ranges
    ({"gains": {"k_v": [80.0, 80.0, -1.0, 2.0, 2.0, 2.0]}}, r"\[gains\] k_v must be positive"),
    ({"nn": {"F_M": [0.0] * 6}}, r"\[nn\] F_M must be positive"),
    ({"nn": {"i_d": [float("inf")] * 6}}, r"\[nn\] i_d must be positive and finite"),
    ({"nn": {"G_M": 0.0}}, r"\[nn\] G_M must be positive: 0\.0"),
    ({"nn": {"kappa": -0.1}}, r"\[nn\] kappa must be non-negative: -0\.1"),
    ({"nn": {"seed": -1}}, r"\[nn\] seed must be a non-negative integer: -1"),
    ({"trajectory": {"radius": 0.0}}, r"\[trajectory\] radius must be positive \[m\]: 0\.0"),
    ({"trajectory": {"period": float("nan")}}, r"\[trajectory\] period must be positive \[s\]: nan"),
    ({"trajectory": {"periods": 0}}, r"\[trajectory\] periods must be a positive integer: 0"),
    ({"trajectory": {"cond_max": 0.5}}, r"\[trajectory\] cond_max must be >= 1: 0\.5"),
    ({"trajectory": {"plane": "xx"}}, r"\[trajectory\] plane must be one of xy, yz, xz: 'xx'"),
    ({"simulation": {"control_rate_hz": 1.0}}, r"\[simulation\] control_rate_hz must be in 10\.\.100000 \[Hz\]"),
    ({"simulation": {"plant_substeps": 0}}, r"\[simulation\] plant_substeps must be an integer in 1\.\.1000: 0"),
    ({"simulation": {"plant_substeps": 1001}}, r"plant_substeps must be an integer in 1\.\.1000: 1001"),
    ({"simulation": {"log_every": 0}}, r"\[simulation\] log_every must be a positive integer: 0"),
    ({"simulation": {"gear_ratio": [0.0] * 6}}, r"\[simulation\] gear_ratio must be non-zero and finite"),
    ({"simulation": {"velocity_filter_tc": -1e-3}}, r"velocity_filter_tc must be non-negative \[s\]"),
    ({"id": {"bandwidth": -5.0}}, r'\[id\] bandwidth must be a positive number \[1/s\] or "matched": -5\.0'),
    ({"id": {"bandwidth": "match"}}, r'bandwidth .* or "matched": \'match\' \(did you mean "matched"\?\)'),
    # run size, before anything is allocated
    ({"trajectory": {"periods": 10**9}},
     r"\[trajectory\] periods = 1000000000 \(a run of 2 \+ 1000000000 x 2 = 2e\+09 s\) is too long: .* over the "
     r"2 GiB limit \(at most 3780\.78 s with log_every = 1"),
])
def test_bad_value_named(over, message):
    with pytest.raises(ConfigError, match=message):
        config.load(overrides=over)


def test_missing_required_key_and_section(shipped):
    cfg = copy.deepcopy(shipped)
    del cfg["gains"]["k_v"]
    with pytest.raises(ConfigError, match=r"config lacks \[gains\] k_v"):
        config.validate(cfg)
    cfg = copy.deepcopy(shipped)
    del cfg["id"]
    with pytest.raises(ConfigError, match=r"config lacks section \[id\] \(keys bandwidth\)"):
        config.validate(cfg)


def test_set_overrides_checked_like_the_file():
    for item, message in (("nosuch.key=1", r"unknown section \[nosuch\]"),
                          ("nn.nosuch=1", r"unknown key \[nn\] nosuch"),
                          ("nn.F_MM=1", r"did you mean F_M\?"),
                          ("trajectory.periods=-3", "positive integer")):
        with pytest.raises(ConfigError, match=message):
            config.load(overrides=config.parse_set([item]))
    # a scalar over a section is a type error, not a crash
    with pytest.raises(ConfigError, match=r"unknown top-level key 'nosuch'"):
        config.load(overrides={"nosuch": 1})


def test_ints_accepted_where_floats_are():
    cfg = config.load(overrides={"trajectory": {"radius": 1, "period": 3}, "gains": {"k_v": [80, 80, 80, 2, 2, 2]},
                                 "id": {"bandwidth": 20}})
    assert cfg["trajectory"]["radius"] == 1


def test_run_bound_limits():
    cfg = config.load()
    longest = config.max_seconds(cfg)
    assert 3600 < longest < 3800  # the one-hour soak fits at 1 kHz with every step logged
    assert config.check_run(cfg, longest) == round(longest * 1000)
    with pytest.raises(ConfigError, match=r"too long"):
        config.check_run(cfg, longest + 1)
    sparse = config.load(overrides={"simulation": {"log_every": 10}})
    assert config.max_seconds(sparse) > 2.5 * longest  # the reference is still one record per step
    assert config.max_seconds(cfg, runs=3) < longest  # `paper` keeps three logs
    for bad, message in ((-1.0, "positive, finite"), (0.0, "positive, finite"), (float("inf"), "positive, finite"),
                         (1e-4, "shorter than one control period")):
        with pytest.raises(ConfigError, match=message):
            config.check_run(cfg, bad)


def test_run_bound_matches_the_simulators_buffers():
    from nnosc.runtime import sim

    assert (config.NREF, config.LOG_WIDTH) == (sim.NREF, sim.LOG_WIDTH)


def test_every_schema_key_documented_in_module_doc():
    for keys in SCHEMA.values():
        for key in keys:
            assert key in config.__doc__, key
