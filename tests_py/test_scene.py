"""Scene building: particle placement and the checks that run before
anything is simulated."""
import numpy as np
import pytest

import sphtank as st
from sphtank import geometry
from sphtank.sim import BOUNDARY, FLUID, MOVING


def test_fill_puts_the_lattice_below_the_level():
    s = st.Scene(dx=0.02, depth=0.2)
    s.tank(length=0.6, height=0.4)
    s.fill()
    b = s.build()
    fluid = b.kind == FLUID
    # cells of 0.02 m fill 0.6 m x 0.2 m exactly: 30 x 10 particles
    assert fluid.sum() == 300
    assert b.z[fluid].max() == pytest.approx(0.19) and b.z[fluid].min() == pytest.approx(0.01)
    assert b.x[fluid].min() == pytest.approx(0.01) and b.x[fluid].max() == pytest.approx(0.59)
    # walls continue the lattice: first layers half a spacing behind the surfaces
    bound = b.kind == BOUNDARY
    assert np.any(np.isclose(b.z[bound], -0.01)) and np.any(np.isclose(b.x[bound], -0.01))
    assert np.all(b.body[fluid] == -1)
    assert b.counts["fluid"] == 300 and b.counts["moving"] == 0


def test_paddle_and_solid():
    s = st.Scene(dx=0.025, depth=0.45)
    s.tank(length=4.0, height=0.8)
    s.piston(wave=st.RegularWave(0.05, 1.2))
    s.solid([(2.5, 0.0), (3.5, 0.3), (4.0, 0.3), (4.0, 0.0)], name="slope")
    s.fill()
    b = s.build()
    moving = b.kind == MOVING
    assert moving.sum() > 50 and np.all(b.body[moving] == 0)
    assert np.all(b.x[moving] < 0.0)  # the paddle stands behind its face at x = 0
    fluid = b.kind == FLUID
    # no water inside the slope
    from sphtank.geometry import inside_polygon
    poly = np.array([(2.5, 0.0), (3.5, 0.3), (4.0, 0.3), (4.0, 0.0)])
    assert not np.any(inside_polygon(np.column_stack([b.x[fluid], b.z[fluid]]), poly))
    assert b.paddles[0].motion()[0] == "piston"


def test_an_inside_corner_of_a_solid_has_wall_particles_behind_it():
    # a crest dropping onto a plateau: the water meets the drop's face and the
    # plateau in a right-angled corner at (0.8, 0.12); each face's layers
    # stop at its ends, and the corner's diagonal held none, so water was
    # pushed into the solid there (it sank through a dike at dx 0.02 m)
    dx = 0.02
    dike = [(0.4, 0.0), (0.7, 0.2), (0.8, 0.2), (0.8, 0.12), (1.2, 0.12), (1.2, 0.0)]
    s = st.Scene(dx=dx, depth=0.1)
    s.tank(length=1.2, height=0.4)
    s.solid(dike, name="dike")
    s.fill(x1=0.4)
    b = s.build()
    nl = s.wall_layers
    wall = np.column_stack([b.x[b.kind == BOUNDARY], b.z[b.kind == BOUNDARY]])
    diag = wall[(wall[:, 0] > 0.8 - nl * dx) & (wall[:, 0] < 0.8) &
                (wall[:, 1] > 0.12 - nl * dx) & (wall[:, 1] < 0.12)]
    # the corner's diagonal is filled on the plateau's lattice (none before):
    # three layers, the middle one shifted half a spacing, whose last point
    # lies on the drop's line, outside this box; the first layer's point
    # under the drop's middle layer, half a spacing from it, is left out
    assert nl == 3 and len(diag) == 2 + 2 + 3, diag
    d = np.hypot(*(diag[:, None, :] - wall[None, :, :]).transpose(2, 0, 1))
    assert np.sort(d, axis=1)[:, 1].min() > 0.7 * dx, "the new ones crowd none"
    assert np.all(geometry.inside_polygon(diag, np.array(dike)))
    # a convex corner (the crest's) gains nothing: its faces' layers overlap
    assert list(geometry.reflex_vertices(np.array(dike))) == [3]


@pytest.mark.parametrize("coefh, layers", [(1.0, 2), (1.4, 3), (1.5, 4)])
def test_walls_are_as_deep_as_the_kernel_reaches(coefh, layers):
    # every wall layer within 2h of the first fluid layer: floor(2 sqrt(2) coefh)
    s = st.Scene(dx=0.02, depth=0.2).physics(coefh=coefh)
    s.tank(length=0.6, height=0.4)
    s.fill()
    b = s.build()
    bed = b.z[(b.kind == BOUNDARY) & (b.x > 0.1) & (b.x < 0.5)]
    assert np.allclose(np.unique(np.round(bed, 6)), -0.02 * (np.arange(layers)[::-1] + 0.5))


def test_the_bed_walls_and_solids_become_outlines_that_hold_every_particle():
    s = st.Scene(dx=0.02, depth=0.2)
    s.tank(length=1.0, height=0.4)
    s.piston(wave=st.RegularWave(0.02, 1.0))  # replaces the left wall
    dike = [(0.6, 0.0), (0.9, 0.15), (0.9, 0.0)]
    s.solid(dike, name="dike")
    s.fill()
    b = s.build()
    # the tank (bed, the wall behind the paddle's bed, the right wall) in one
    # piece, and the dike; the paddle moves, so it is none
    assert len(b.outlines) == 2
    assert np.allclose(b.outlines[-1], dike)
    fluid = np.column_stack([b.x[b.kind == FLUID], b.z[b.kind == FLUID]])
    for poly in b.outlines:
        assert not np.any(geometry.inside_polygon(fluid, poly)), "fluid starts inside"
    # every wall particle, under the paddle's whole stroke and at the far
    # wall, lies inside the tank's outline, and ten wall thicknesses from its
    # outer edges: the nearest edge to any of them is a face the water touches
    tank = b.outlines[0]
    wall = np.column_stack([b.x[b.kind == BOUNDARY], b.z[b.kind == BOUNDARY]])
    wall = wall[((wall[:, 1] < 0.0) | (wall[:, 0] > 1.0)) & (wall[:, 1] < 0.39)]  # bed, right wall
    assert np.all(geometry.inside_polygon(wall, tank))
    assert tank[:, 0].min() < wall[:, 0].min() - 0.5 and tank[:, 1].min() < -0.5
    assert tank[:, 0].max() > wall[:, 0].max() + 0.5
    assert s.physics(no_penetration=False).build().outlines == []


def test_too_shallow_walls_are_refused():
    s = st.Scene(dx=0.02, depth=0.2, wall_layers=2).physics(coefh=1.4)
    with pytest.raises(ValueError, match="wall_layers 2 is too few for coefh 1.4"):
        s.tank(length=0.6, height=0.4)


@pytest.mark.parametrize("build, message", [
    (lambda: st.Scene(dx=-0.01, depth=0.45), "dx -0.01 must be"),
    (lambda: st.Scene(dx=0.02, depth=0.45).tank(length=-3.0, height=1.0), "tank length -3.0"),
    (lambda: st.Scene(dx=0.02, depth=0.45).tank(length=3.0, height=0.3),
     "tank height 0.3 m is below the water depth"),
    (lambda: st.Scene(dx=0.15, depth=0.45).tank(3.0, 0.8).fill().build(),
     "puts 3.0 particles across the depth"),
    (lambda: st.Scene(dx=0.02, depth=0.45).tank(3.0, 0.8).fill()
     .solid([(1, 0), (2, 0.5), (2, 0)], name="dike").fluid_box(1.5, 0.0, 2.5, 0.4).build(),
     "fluid box .* overlaps solid 'dike'"),
    (lambda: st.Scene(dx=0.02, depth=0.45).tank(3.0, 0.8).fluid_box(-1, 0, 1, 0.4).build(),
     "reaches outside the tank"),
    (lambda: st.Scene(dx=0.02, depth=0.45).tank(3.0, 0.8).fill().gauge(5.0).build(),
     "gauge at x = 5 is outside the tank"),
    (lambda: st.Scene(dx=0.02, depth=0.45).physics(viscocity="laminar"),
     "unknown physics option 'viscocity'"),
    (lambda: st.Scene(dx=0.02, depth=0.45).physics(filter="gauss"), "filter 'gauss' must be"),
    (lambda: st.Scene(dx=0.02, depth=0.45).physics(dt=-1.0), "dt -1.0 must be"),
    (lambda: st.Scene(dx=0.02, depth=0.45).physics(no_penetration="yes"),
     "no_penetration 'yes' must be True or False"),
    (lambda: st.Scene(dx=0.02, depth=0.45).fill().build(), "no tank"),
    (lambda: st.Scene(dx=0.02, depth=0.45).tank(3, 0.8).build(), "no fluid"),
    (lambda: st.Scene(dx=0.02, depth=0.45).fluid_box(1, 0, 0.5, 1), "positive size"),
    (lambda: st.Scene(dx=0.02, depth=0.45).solid([(0, 0), (1, 1)]), "at least 3"),
    (lambda: st.Scene(dx=0.02, depth=0.45).damping_zone(3.0, 3.0), "non-zero length"),
    (lambda: st.Scene(dx=0.02, depth=0.45).tank(3, 0.8)
     .piston(wave=st.RegularWave(0.05, 1.2), gain="fast"), "gain 'fast'"),
])
def test_bad_scenes_raise_before_running(build, message):
    with pytest.raises(ValueError, match=message):
        build()


@pytest.mark.parametrize("edit, message", [
    (lambda s: s.gauge(1.0, name="a,b"), "without commas"),
    (lambda s: s.gauge(1.0, name="a\nb"), "line breaks"),
    (lambda s: (s.gauge(1.0), s.gauge(1.001)), "share the column name 'eta_x1.00'"),
    (lambda s: s.probe(1.0, 5.0), "outside the tank"),
    (lambda s: (s.solid([(0.8, 0), (0.8, 0.1), (1.2, 0.1), (1.2, 0)], name="box"),
                s.probe(1.0, 0.05)), "inside solid 'box'"),
    (lambda s: s.damping_zone(10.0, 12.0), "outside the tank"),
])
def test_bad_gauges_probes_and_zones_are_refused(edit, message):
    s = st.Scene(dx=0.05, depth=0.3)
    s.tank(length=2.0, height=0.5)
    s.fill()
    with pytest.raises(ValueError, match=message):
        edit(s)
        s.build()


def test_a_huge_stroke_is_refused_before_any_memory(recwarn):
    s = st.Scene(dx=0.05, depth=0.3)
    s.tank(length=2.0, height=0.5)
    s.piston(wave=st.RegularWave(100.0, 1e4))  # a stroke of kilometres
    s.fill()
    with pytest.raises(ValueError, match="needs a bed of"):
        s.build()
