import numpy as np
import pytest

from pfnav.analysis.fixed_points import (
    FixedPoint,
    as_array,
    counts,
    find_fixed_points,
    fixed_points_on_grid,
    read_csv,
    transitions,
    write_csv,
)
from pfnav.heading.fields import NLADParams, nlad_fig2_field, wrap_angle
from pfnav.heading.parameters import pitchfork_distance


def by_kind(points, kind):
    return [p for p in points if p.kind == kind]


@pytest.mark.parametrize("a", [0.3, -2.0, np.pi])
def test_sine_zeros_and_slopes(a):
    pts = find_fixed_points(lambda p: -2.0 * np.sin(p - a))
    assert [p.kind for p in pts].count("attractor") == 1 and len(pts) == 2
    att, rep = by_kind(pts, "attractor")[0], by_kind(pts, "repeller")[0]
    assert abs(wrap_angle(att.phi - a)) < 1e-12
    assert abs(wrap_angle(rep.phi - a - np.pi)) < 1e-12
    assert att.slope == pytest.approx(-2.0, rel=1e-7) and rep.slope == pytest.approx(2.0, rel=1e-7)
    assert -np.pi < att.phi <= np.pi and -np.pi < rep.phi <= np.pi
    assert not att.is_jump and att.strength == pytest.approx(2.0, rel=1e-7)


def test_sawtooth_jump_repeller_and_jump_attractor():
    a = 1.0
    pts = find_fixed_points(lambda p: -wrap_angle(p - a))  # eq 30: zero attractor + jump repeller
    att, rep = by_kind(pts, "attractor"), by_kind(pts, "repeller")
    assert len(att) == 1 and len(rep) == 1
    assert att[0].phi == pytest.approx(a, abs=1e-12) and att[0].slope == pytest.approx(-1.0, rel=1e-7)
    assert rep[0].is_jump and rep[0].slope == np.inf
    assert abs(wrap_angle(rep[0].phi - a - np.pi)) < 1e-10
    pts = find_fixed_points(lambda p: wrap_angle(p - a))  # jump attractor at a + pi
    att = by_kind(pts, "attractor")[0]
    assert att.is_jump and att.slope == -np.inf and abs(wrap_angle(att.phi - a - np.pi)) < 1e-10


def test_jump_without_sign_change_is_not_a_fixed_point():
    assert find_fixed_points(lambda p: 1.0 + 0.5 * wrap_angle(p) / np.pi) == []
    assert find_fixed_points(lambda p: np.zeros_like(p)) == []  # degenerate: every point fixed


def test_jump_crossing_inside_a_cell():
    def f(p):  # +1 on (-1.2, 0.4), -1 elsewhere: jump repeller at -1.2, jump attractor at 0.4
        return np.where((p > -1.2) & (p < 0.4), 1.0, -1.0)

    def g(p):  # the jump at -1.2 smoothed into a zero crossing of slope 5
        return f(p) * np.minimum(1.0, 5.0 * np.abs(p + 1.2))

    pts = find_fixed_points(f)
    assert [(p.kind, p.slope) for p in pts] == [("repeller", np.inf), ("attractor", -np.inf)]
    assert pts[0].phi == pytest.approx(-1.2, abs=1e-10) and pts[1].phi == pytest.approx(0.4, abs=1e-10)
    pts = find_fixed_points(g)
    assert [p.kind for p in pts] == ["repeller", "attractor"]
    assert not pts[0].is_jump and pts[0].slope == pytest.approx(5.0, rel=1e-6)
    assert pts[1].is_jump and pts[1].phi == pytest.approx(0.4, abs=1e-10)


def test_near_degenerate_pitchfork_triples():
    eps = 5e-4  # zeros 0 and +-asin(eps), 5e-4 apart, inside one grid cell (h = 1.5e-3)
    pts = find_fixed_points(lambda p: np.sin(p) * (eps**2 - np.sin(p) ** 2), n_grid=4096)
    assert len(pts) == 6
    a, s = np.arcsin(eps), 2 * eps**2 * np.sqrt(1 - eps**2)
    expect = {0.0: ("repeller", eps**2), a: ("attractor", -s), -a: ("attractor", -s),
              np.pi: ("attractor", -(eps**2)), np.pi - a: ("repeller", s), -np.pi + a: ("repeller", s)}
    for phi, (kind, slope) in expect.items():
        match = [p for p in pts if abs(wrap_angle(p.phi - phi)) < 1e-9]
        assert len(match) == 1, phi
        assert match[0].kind == kind and match[0].slope == pytest.approx(slope, rel=1e-4)


def test_near_degenerate_pair_without_sign_change_at_samples():
    eps = 5e-4  # cos(phi) - cos(eps): repeller at -eps, attractor at +eps, 1e-3 apart, same cell
    pts = find_fixed_points(lambda p: np.cos(p - 0.7) - np.cos(eps))
    assert [p.kind for p in pts] == ["repeller", "attractor"]
    assert pts[0].phi == pytest.approx(0.7 - eps, abs=1e-10)
    assert pts[1].phi == pytest.approx(0.7 + eps, abs=1e-10)
    assert pts[0].slope == pytest.approx(np.sin(eps), rel=1e-5)
    assert pts[1].slope == pytest.approx(-np.sin(eps), rel=1e-5)


def test_grid_csv_roundtrip_and_counts(tmp_path):
    ds = np.array([-1.0, 0.5, 2.0])
    rows = fixed_points_on_grid(lambda phi, d: -np.sin(phi - d), ds, n_grid=512)
    assert rows.dtype.names == ("d", "phi", "kind", "slope")
    assert counts(rows) == {-1.0: (1, 1), 0.5: (1, 1), 2.0: (1, 1)}
    att = rows[rows["kind"] == "attractor"]
    np.testing.assert_allclose(att["phi"], ds, atol=1e-12)
    path = write_csv(rows, tmp_path / "fp.csv")
    assert path.read_text().splitlines()[0] == "d,phi,kind,slope"
    back = read_csv(path)
    np.testing.assert_array_equal(back, rows)
    pts = [FixedPoint(0.1, "repeller", np.inf, 0.3)]
    assert read_csv(write_csv(pts, tmp_path / "j.csv"))["slope"][0] == np.inf
    np.testing.assert_array_equal(as_array(pts)["kind"], ["repeller"])


def test_pitchfork_distance_matches_finder_for_random_parameters():
    rng = np.random.default_rng(20240611)
    for _ in range(5):
        beta2, lambda_t = rng.uniform(0.1, 0.4), rng.uniform(0.5, 2.0)
        beta1 = lambda_t * np.exp(rng.uniform(1.0, 4.0))
        p = NLADParams(beta1=beta1, beta2=beta2, lambda_t=lambda_t, dtheta=np.deg2rad(rng.uniform(20, 60)),
                       robot_radius=rng.uniform(0.05, 0.3), sensor_angles=(0.0,))
        d_star = pitchfork_distance(beta1, beta2, lambda_t)
        ds = np.linspace(0.5 * d_star, 1.5 * d_star, 60)  # d* itself (degenerate) is not on the grid
        rows = fixed_points_on_grid(nlad_fig2_field(p), ds, n_grid=1024)
        at0 = rows[np.abs(rows["phi"]) < 1e-9]
        assert len(at0) == len(ds)  # phi = psi_t is a fixed point at every distance
        rep = at0["d"][at0["kind"] == "repeller"]
        att = at0["d"][at0["kind"] == "attractor"]
        assert rep.max() < att.min()  # repeller close to the obstacle, attractor far away
        assert rep.max() <= d_star <= att.min() and att.min() - rep.max() <= ds[1] - ds[0] + 1e-12
        # supercritical: two new attractors appear right where phi = 0 turns into a repeller
        (t,) = [t for t in transitions(rows, ds) if t[0] <= d_star <= t[1]]
        assert t[2] == (t[3][0] + 1, t[3][1] + 1)  # (d < d*, d > d*) = (2+2, 1+1) in the Fig-2 setting
