"""The analytic answers DropLab's validation runs are held to (README "Accuracy" and
"Convergence", METHOD.md section 6), for plotting theory beside runs. SI units, angles in
degrees. Simulation.reference() gives a case's own answers.
"""

from . import _droplab


def cap(area, angle):
    """The 2D circular cap of `area` (m^2, per metre of depth) on a wall at contact angle
    `angle`: A = R^2 (theta - sin theta cos theta), contact length 2 R sin theta, height
    R (1 - cos theta). Returns a dict with radius, contact_length, height (m)."""
    return _droplab._cap(float(area), float(angle))


def meniscus(width, angle):
    """The meniscus between two walls `width` apart at contact angle `angle` (through the main
    phase, at zero gravity): an arc of radius W / (2 |cos theta|); its level moves at the walls by
    `rise` and at the centre by `level_centre` (m), so that each liquid keeps its area. Returns a
    dict with radius (inf when flat), rise, level_centre."""
    return _droplab._meniscus(float(width), float(angle))


def laplace_jump(sigma, radius):
    """The 2D Laplace pressure jump sigma / R of a free drop of radius R (Pa)."""
    if not radius > 0:
        raise _droplab.CaseError("radius: expected a positive number")
    return float(sigma) / float(radius)


def sessile_drop(area, angle, b):
    """The 2D drop of `area` on a wall under a body force across it: the Young-Laplace shape,
    with b = (rho_drop - rho_around) g / sigma (1/m^2; > 0 presses it on). Returns a dict with
    contact_length, height (m) and apex_curvature (1/m); NaN where no such shape exists."""
    return _droplab._sessile_drop(float(area), float(angle), float(b))


def drop_mode(radius, rho_in, mu_in, rho_out, mu_out, sigma, n=2):
    """The shape mode n of a viscous 2D drop of radius R in another viscous fluid, from the
    linear theory of README "Convergence": its period (s) and amplitude decay rate (1/s), and
    Lamb's inviscid period for comparison. Returns a dict with period, decay_rate,
    inviscid_period."""
    return _droplab._drop_mode(float(radius), float(rho_in), float(mu_in), float(rho_out),
                               float(mu_out), float(sigma), int(n))
