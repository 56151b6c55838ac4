"""Table loading and evaluation: errors against the command line's
messages, domain flags and invalid nodes against stab-core's documented
rules, and the synthetic linear table against its closed form."""

import math
import struct

import numpy as np
import pytest

import stab_toolkit as st
from conftest import HORUS_TABLE, INVALID_NODE_TABLE, SYNTHETIC_TABLE, point_toml


def corrupted(data: bytes, how: str) -> bytes:
    """The table bytes damaged in one way (layout: stab-core/src/table/mod.rs)."""
    raw = bytearray(data)
    if how == "crc":
        raw[len(raw) // 2] ^= 0x01  # one bit in the data region
    elif how == "version":
        raw[8:10] = struct.pack("<H", 3)  # newer than this build reads
    elif how == "magic":
        raw[0:1] = b"X"
    elif how == "truncated":
        del raw[-10:]
    return bytes(raw)


EXPECTED_START = {
    "crc": "table rejected: CRC-32 mismatch: stored 0x",
    "version": "table rejected: table format version 3 is not supported (this build reads versions 1 to 2)",
    "magic": "table rejected: not a coefficient table (bad magic)",
    "truncated": "table rejected: table truncated: ",
}


@pytest.mark.parametrize("how", sorted(EXPECTED_START))
def test_damaged_table_raises_with_the_cli_message(how, cli, tmp_path):
    damaged = corrupted(HORUS_TABLE.read_bytes(), how)
    with pytest.raises(st.TableError) as from_bytes:
        st.Table.from_bytes(damaged)
    assert str(from_bytes.value).startswith(EXPECTED_START[how]), str(from_bytes.value)

    path = tmp_path / "damaged.stab"
    path.write_bytes(damaged)
    with pytest.raises(st.TableError) as from_file:
        st.Table.load(path)
    # The command line rejects the same file with the same text.
    assert str(from_file.value) == cli.error("analyze", "--table", str(path))
    assert str(from_file.value) == f"{path}: {from_bytes.value}"


def test_missing_file_is_an_input_error_with_the_cli_message(cli, tmp_path):
    path = tmp_path / "absent.stab"
    with pytest.raises(st.InputError) as error:
        st.Table.load(path)
    assert str(error.value) == cli.error("analyze", "--table", str(path))


def test_out_of_domain_raises_or_flags_as_the_cli_does(horus, cli, tmp_path):
    # Mach 3 lies above the clean grid's last Mach (2.0).
    point_file = tmp_path / "m3.toml"
    point_file.write_text(point_toml(mach=3.0, altitude=25_000.0, alpha_deg=10.0))
    point = st.Point.from_toml(point_file)

    with pytest.raises(st.DomainError) as error:
        st.analyze_point(point, horus)
    expected = cli.error("modes", "--input", str(point_file), "--table", str(HORUS_TABLE))
    assert str(error.value) == expected
    assert (error.value.variable, error.value.value) == ("mach", 3.0)
    assert (error.value.min, error.value.max) == (0.75, 2.0)

    clamped = st.analyze_point(point, horus, domain="clamp")
    cli_doc = cli.json(
        "modes", "--input", str(point_file), "--table", str(HORUS_TABLE), "--json",
        "--domain", "clamp",
    )
    assert clamped.out_of_domain
    assert "OUT OF DOMAIN" in cli_doc["table_lookup"]
    assert clamped.to_json() == cli_doc


def test_evaluation_flags_and_clamping(horus):
    alpha = math.radians(10.0)
    with pytest.raises(st.DomainError):
        horus.evaluate(3.0, alpha)
    clamped = horus.evaluate(3.0, alpha, domain="clamp")
    flags = clamped.flags
    assert flags.mach and flags.any and clamped.out_of_domain
    assert not (flags.alpha or flags.beta or flags.body_flap or flags.elevon_left
                or flags.elevon_right or flags.rudder)
    # DomainPolicy::ClampAndFlag (stab-core/src/table/mod.rs) evaluates at
    # the nearest edge node: the value equals the one at Mach 2.0 exactly.
    edge = horus.evaluate(2.0, alpha)
    assert not edge.out_of_domain
    np.testing.assert_array_equal(clamped.value.as_array(), edge.value.as_array())
    extrapolated = horus.evaluate(3.0, alpha, domain="extrapolate")
    assert extrapolated.flags.mach
    # ExtrapolateAndFlag extends the edge cell linearly: value(edge) + slope * dMach.
    expected = edge.value.as_array() + extrapolated.d_mach.as_array() * 1.0
    np.testing.assert_allclose(extrapolated.value.as_array(), expected, rtol=0, atol=1e-12)


def test_invalid_node_raises_with_grid_and_indices(cli, tmp_path):
    # The fixture marks clean node [1, 1, 1] invalid, as a sweep marks a case
    # that did not converge; node_values reports that, evaluation there fails
    # under every domain policy, and so do the analysis and the command line.
    table = st.Table.load(INVALID_NODE_TABLE)
    assert table.node_values("clean", (1, 1, 1)) is None
    assert table.node_values("clean", (0, 0, 0)) is not None
    axes = table.axes["clean"]
    mach, alpha = float(axes["mach"][1]), float(axes["alpha"][1])
    for domain in ("error", "clamp", "extrapolate"):
        with pytest.raises(st.InvalidNodeError) as error:
            table.evaluate(mach, alpha, domain=domain)
        assert error.value.grid == "clean"
        assert error.value.indices[:2] == (1, 1)
        assert isinstance(error.value, st.TableError)
    # A look-up whose cells stay clear of the node is served.
    assert table.evaluate(float(axes["mach"][3]), alpha).value is not None

    point_file = tmp_path / "invalid.toml"
    point_file.write_text(
        point_toml(mach=mach, altitude=20_000.0, alpha_deg=math.degrees(alpha))
    )
    with pytest.raises(st.InvalidNodeError) as error:
        st.analyze_point(st.Point.from_toml(point_file), table)
    assert str(error.value) == cli.error(
        "modes", "--input", str(point_file), "--table", str(INVALID_NODE_TABLE)
    )


# The synthetic table's closed form (tests/src/fixtures.rs,
# LinearAero::horus_like): C = base + d_mach M + d_alpha a + d_beta b +
# sum d_s delta_s, coefficient order drag, lift, side, roll, pitch, yaw.
BASE = np.array([0.05, -0.05, 0.0, 0.0, 0.004, 0.0])
D_MACH = np.array([-0.03, -0.08, 0.0, 0.0, 0.01, 0.0])
D_ALPHA = np.array([0.9, 1.9, 0.0, 0.0, -0.05, 0.0])
D_BETA = np.array([0.0, 0.0, -1.0, -0.08, 0.0, 0.03])
D_SURFACE = {
    "body_flap": np.array([0.05, 0.2, 0.0, 0.0, -0.02, 0.0]),
    "elevon_left": np.array([0.03, 0.15, 0.0, -0.04, -0.03, 0.005]),
    "elevon_right": np.array([0.03, 0.15, 0.0, 0.04, -0.03, -0.005]),
    "rudder": np.array([0.01, 0.0, 0.1, 0.01, 0.0, -0.04]),
}


@pytest.mark.parametrize(
    "mach, alpha_deg, beta_deg, deflections_deg",
    [
        (0.9, 3.0, 1.5, {"body_flap": -12.0, "elevon_left": 7.0, "elevon_right": -4.0, "rudder": 2.5}),
        (2.2, 17.5, -3.3, {"body_flap": 25.0, "elevon_left": -20.0, "elevon_right": 11.0, "rudder": -9.0}),
        (1.2, 10.0, 0.0, {}),  # on nodes: derivatives are averaged slopes
    ],
)
def test_synthetic_linear_table_matches_its_closed_form(mach, alpha_deg, beta_deg, deflections_deg):
    table = st.Table.load(SYNTHETIC_TABLE)
    alpha, beta = math.radians(alpha_deg), math.radians(beta_deg)
    deflections = {k: math.radians(v) for k, v in deflections_deg.items()}
    e = table.evaluate(mach, alpha, beta, **deflections)
    expected = BASE + D_MACH * mach + D_ALPHA * alpha + D_BETA * beta
    for surface, delta in deflections.items():
        expected = expected + D_SURFACE[surface] * delta
    # Nodes are stored as f32 (relative 6e-8 of values up to ~1): the
    # multilinear interpolant reproduces a linear function to that rounding.
    np.testing.assert_allclose(e.value.as_array(), expected, rtol=0, atol=1e-6)
    # Slopes are differences of f32 nodes over cells of >= 5 deg (0.087 rad)
    # or 0.5 Mach: rounding error up to ~2 * 6e-8 * 2 / 0.087 = 3e-6.
    np.testing.assert_allclose(e.d_mach.as_array(), D_MACH, rtol=0, atol=1e-5)
    np.testing.assert_allclose(e.d_alpha.as_array(), D_ALPHA, rtol=0, atol=1e-5)
    np.testing.assert_allclose(e.d_beta.as_array(), D_BETA, rtol=0, atol=1e-5)
    for surface, slope in e.d_deflection.items():
        np.testing.assert_allclose(slope.as_array(), D_SURFACE[surface], rtol=0, atol=1e-5)
    assert not e.out_of_domain


def test_reference_and_provenance_are_the_tables(horus):
    # The table's header holds the reference data of stab-core's
    # Vehicle::HORUS_2B (horus-2b.md) and the sweep's moment point x = 14 m.
    assert horus.reference == {
        "s_ref": 110.0, "b_ref": 13.0, "c_ref": 23.0, "moment_reference": [14.0, 0.0, 0.0]
    }
    assert horus.provenance["generator"].startswith("aero-host")
    assert len(horus.provenance["input_hash"]) == 64
    assert st.Table.from_bytes(horus.to_bytes()).reference == horus.reference
