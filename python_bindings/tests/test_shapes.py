"""Shapes and implicit functions: loading, fitting, evaluation, transforms, bad input."""

import numpy as np
import pytest

import isoswarm


def test_builtin_names_and_load(g_shape, tmp_path):
    assert "G" in isoswarm.Shape.builtin_names()
    assert g_shape.name == "G" and len(g_shape.constraints) == g_shape.report.constraints
    assert g_shape.constraints.shape[1] == 3
    assert all(o.shape[1] == 2 for o in g_shape.outlines)
    assert g_shape.outline_length > 10
    b = g_shape.bounds
    assert b[0] < b[2] and b[1] < b[3]
    assert isinstance(g_shape.source, str)
    assert isoswarm.Shape.load("G").name == "G"
    text = _shape_file("er1_ellipse").read_text()
    p = tmp_path / "e.toml"
    p.write_text(text)
    assert isoswarm.Shape.from_file(p).name == isoswarm.Shape.load(str(p)).name
    assert isoswarm.Shape.from_toml(text).name


def _shape_file(name):
    import pathlib
    return pathlib.Path(__file__).parents[2] / "models" / "shapes" / f"{name}.toml"


def test_shape_errors_carry_the_rust_message(tmp_path):
    with pytest.raises(isoswarm.ShapeError, match="unknown shape 'Q'"):
        isoswarm.Shape.builtin("Q")
    bad = tmp_path / "bad.toml"
    bad.write_text("name = 'x'\n[sampling]\non_curve = 'many'\n")
    with pytest.raises(isoswarm.ShapeError, match=r"bad\.toml"):
        isoswarm.Shape.from_file(bad)
    with pytest.raises(isoswarm.Error):
        isoswarm.Shape.from_file(tmp_path / "missing.toml")


def test_evaluate_value_and_gradient(g_shape):
    pts = np.array([[0.0, 0.0], [3.0, 1.0], [-2.0, 4.0]])
    f, g = g_shape.evaluate(pts)
    assert f.shape == (3,) and g.shape == (3, 2)
    fn = g_shape.function
    for i, (x, y) in enumerate(pts):
        assert f[i] == pytest.approx(fn.value(x, y))
        assert g[i] == pytest.approx(fn.gradient(x, y))
    # Fortran-order input (zero copy) gives the same numbers.
    f2, g2 = fn.evaluate(np.asfortranarray(pts))
    np.testing.assert_array_equal(f, f2)
    np.testing.assert_array_equal(g, g2)
    fx, gx, gy = fn.evaluate_xy(pts[:, 0].copy(), pts[:, 1].copy())
    np.testing.assert_array_equal(fx, f)
    np.testing.assert_array_equal(np.column_stack([gx, gy]), g)
    np.testing.assert_array_equal(fn.values(pts), f)
    np.testing.assert_array_equal(fn(pts), f)
    # Lists are accepted.
    assert fn.values([[0.0, 0.0]])[0] == pytest.approx(f[0])


@pytest.mark.parametrize(
    "bad, exc, match",
    [
        (np.zeros((3, 3)), ValueError, r"points must have shape \(N, 2\), got \(3, 3\)"),
        (np.zeros(4), ValueError, r"points must have shape \(N, 2\), got \(4,\)"),
        (np.zeros((3, 2), dtype=np.float32), TypeError, "float64.*float32"),
        (np.full((3, 2), 2**60), TypeError, "float64.*int64 with values float64 cannot hold exactly"),
        (np.zeros((3, 2), dtype=bool), TypeError, "float64.*bool"),
        ("nope", TypeError, "points must be a numpy.ndarray"),
    ],
)
def test_evaluate_rejects_wrong_shapes_and_dtypes(g_shape, bad, exc, match):
    with pytest.raises(exc, match=match):
        g_shape.function.evaluate(bad)


def test_fit_from_arrays(circle_points):
    f = isoswarm.ImplicitFunction.fit(circle_points, inside=np.array([[0.0, 0.0]]), value=2.0)
    assert f.value(0, 0) == pytest.approx(-2.0)
    assert f.value(5, 0) > 0
    assert len(f) == 13 and f.report.constraints == 13 and f.report.condition > 0
    assert "FitReport" in repr(f.report) and f.report.max_relative_residual < 1e-6
    f3 = isoswarm.ImplicitFunction.fit(circle_points, outside=np.array([[4.0, 0.0, 2.0]]),
                                       inside=np.array([[0.0, 0.0, -2.0]]))
    assert f3.value(4, 0) == pytest.approx(2.0)
    g = isoswarm.ImplicitFunction.from_constraints(
        np.vstack([np.column_stack([circle_points, np.zeros(12)]), [[0, 0, -2.0]]]))
    assert g.value(0, 0) == pytest.approx(-2.0)
    h = isoswarm.ImplicitFunction.from_parts(f.centres, f.weights, f.affine_part)
    assert h.value(1.0, 0.5) == pytest.approx(f.value(1.0, 0.5)) and h.report is None
    a = isoswarm.ImplicitFunction.affine(1.0, 2.0, 0.0)
    assert a.value(1, 0) == 3.0


def test_fit_errors(circle_points):
    with pytest.raises(isoswarm.FitError, match="need at least 3 constraint points, got 2"):
        isoswarm.ImplicitFunction.fit(circle_points[:2])
    with pytest.raises(isoswarm.FitError, match="all 12 constraints have value 0"):
        isoswarm.ImplicitFunction.fit(circle_points)
    line = np.column_stack([np.arange(5.0), np.zeros(5)])
    with pytest.raises(isoswarm.FitError, match="collinear"):
        isoswarm.ImplicitFunction.fit(line, inside=np.array([[10.0, 0.0]]))
    with pytest.raises(ValueError, match=r"inside\[0\] has value 1: inside values must be negative"):
        isoswarm.ImplicitFunction.fit(circle_points, inside=np.array([[0.0, 0.0, 1.0]]))
    with pytest.raises(ValueError, match=r"on_curve must have shape \(N, 2\)"):
        isoswarm.ImplicitFunction.fit(np.zeros((4, 3)))
    with pytest.raises(ValueError, match="value must be finite"):
        isoswarm.ImplicitFunction.fit(circle_points, value=-1.0)
    with pytest.raises(ValueError, match=r"weights must have shape \(12,\), got \(3,\)"):
        isoswarm.ImplicitFunction.from_parts(circle_points, np.zeros(3), (0, 0, 0))
    with pytest.raises(isoswarm.FitError, match="affine part"):
        isoswarm.ImplicitFunction.from_parts(circle_points, np.zeros(12), (np.nan, 0, 0))
    assert issubclass(isoswarm.FitError, isoswarm.Error)


def test_transforms(circle_points):
    f = isoswarm.ImplicitFunction.fit(circle_points, inside=np.array([[0.0, 0.0]]), value=2.0)
    t = isoswarm.Similarity(tx=5.0, ty=-1.0, rotation=0.3, scale=2.0)
    assert (t.tx, t.ty, t.rotation, t.scale) == (5.0, -1.0, 0.3, 2.0)
    ft = f.transformed(t)
    assert ft.value(5.0, -1.0) == pytest.approx(2.0 * f.value(0.0, 0.0))
    assert f.transformed(tx=5.0, ty=-1.0, rotation=0.3, scale=2.0).value(1, 1) == pytest.approx(ft.value(1, 1))
    assert f.transformed((5.0, -1.0, 0.3, 2.0)).value(1, 1) == pytest.approx(ft.value(1, 1))
    p = np.array([[1.0, 2.0]])
    np.testing.assert_allclose(t.invert(t.apply(p)), p)
    assert t == isoswarm.Similarity(5.0, -1.0, 0.3, 2.0) and "Similarity(" in repr(t)
    with pytest.raises(ValueError, match="scale > 0"):
        isoswarm.Similarity(scale=0.0)
    with pytest.raises(TypeError, match="transform must be"):
        f.transformed("east")
    s = isoswarm.Shape.circle(0, 0, 2.0)
    assert s.transformed(tx=1.0).value(1.0, 0.0) == pytest.approx(s.function.value(0.0, 0.0))


def test_generated_shapes_grid_and_contour():
    e = isoswarm.Shape.ellipse(0, 0, 3.0, 1.5, rotation=0.2)
    assert e.contains(0, 0) and not e.contains(5, 0)
    assert e.signed_distance(0, 0) < 0
    sq = isoswarm.Shape.from_polygons("sq", [np.array([[-2.0, -2], [2, -2], [2, 2], [-2, 2]])],
                                      on_curve=40, inside=8, outside=8)
    assert sq.name == "sq" and sq.function.value(0, 0) < 0
    grid = sq.function.grid((-3, -3, 3, 3), nx=31, ny=21)
    assert grid.shape == (21, 31) and grid[10, 15] < 0
    pieces = sq.function.zero_contour((-3, -3, 3, 3))
    assert len(pieces) == 1 and pieces[0].shape[1] == 2
    with pytest.raises(ValueError, match="nx and ny"):
        sq.function.grid((-3, -3, 3, 3), nx=1)
    with pytest.raises(ValueError, match="non-empty finite rectangle"):
        sq.function.zero_contour((1, 1, 0, 0))
    with pytest.raises(isoswarm.ShapeError, match="outline 0"):
        isoswarm.Shape.from_polygons("bad", [np.array([[0.0, 0.0], [1.0, 0.0]])])
    with pytest.raises(ValueError, match=r"outlines\[0\] must have shape"):
        isoswarm.Shape.from_polygons("bad", [np.zeros((3, 3))])
    assert "Shape(" in repr(sq) and "ImplicitFunction(" in repr(sq.function)


def test_grid_takes_bounds_in_the_order_zero_contour_does_and_the_old_order_with_a_warning():
    f = isoswarm.Shape.builtin("er1_ellipse").function
    bounds = (-4.0, -1.0, 2.0, 3.0)  # min_x, min_y, max_x, max_y: not symmetric, so an order slip shows
    g = f.grid(bounds, nx=7, ny=5)
    xs, ys = np.linspace(-4.0, 2.0, 7), np.linspace(-1.0, 3.0, 5)
    X, Y = np.meshgrid(xs, ys)
    np.testing.assert_allclose(g, f.values(np.column_stack([X.ravel(), Y.ravel()])).reshape(5, 7), atol=1e-12)
    np.testing.assert_array_equal(f.grid(bounds, 7, 5), g)
    with pytest.warns(DeprecationWarning, match=r"grid\(x0, x1, y0, y1\) is deprecated"):
        old = f.grid(-4.0, 2.0, -1.0, 3.0, nx=7, ny=5)
    np.testing.assert_array_equal(old, g)
    with pytest.raises(ValueError, match="non-empty finite rectangle"):
        f.grid((2.0, -1.0, -4.0, 3.0))
    with pytest.raises(TypeError, match="bounds must be a tuple"):
        f.grid("square")
