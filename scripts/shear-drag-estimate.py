#!/usr/bin/env python3
"""The shear speed at which a drop's drag reaches what a hysteresis window holds.

    scripts/shear-drag-estimate.py [CASE] [--angle DEG]

CASE (default cases/shear_hysteresis.toml) is a case with a `shear_drive` event: the drive holds
the continuous phase above `above` at V(y) = 4 U y (l - y) / l^2 (l the event's `height`, U its
`peak_speed`), so the drop sits in the channel between the floor and a layer that moves at
V(above). The drop is taken as the rigid circular cap of its area at the wall's static angle
(or --angle), and the channel's flow over it by lubrication theory (Reynolds' equation, periodic
in x): with the gap h(x) between the cap and the layer, the flux is
q = (V / 2) int h^-2 / int h^-3, the pressure gradient p' = 12 mu (V h / 2 - q) / h^3, and the
drag on the cap is its wall shear plus its form drag,

    D = int over the cap of (mu V / h - h p' / 2 - s p') dx,     s(x) the cap's height.

D is linear in V; the drop starts to slide when D reaches what the two lines can hold,
sigma (cos theta_R - cos theta_A) per unit length (the 2D Furmidge bound), so

    U* = sigma (cos theta_R - cos theta_A) / (D / U).

Why this is an estimate, not an answer: a fluid drop's surface moves with the flow, which
lowers its shear drag (so U* rises); the drop leans into the flow (its front angle grows), the
cap's sides are too steep for lubrication to be exact, and the channel's Reynolds number
V above / nu is some 60 at 0.6 m/s. The flat-plate estimate (the layer's shear V / above over
the drop's length, no blockage) is printed beside it to show what the blockage adds.
Standard library only.
"""
import argparse
import math
import sys
import tomllib


def fail(message):
    sys.exit(f"shear-drag-estimate.py: {message}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("case", nargs="?", default="cases/shear_hysteresis.toml")
    parser.add_argument("--angle", type=float, help="the cap's angle in degrees "
                        "(default: the case's surface.contact_angle)")
    parser.add_argument("--cells", type=int, default=200000,
                        help="midpoint cells over the period (default 200000)")
    args = parser.parse_args()
    try:
        with open(args.case, "rb") as f:
            case = tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError) as e:
        fail(f"{args.case}: {e}")

    drives = [e for e in case.get("events", []) if e.get("kind") == "shear_drive"]
    if not drives:
        fail(f"{args.case}: no [[events]] of kind \"shear_drive\"")
    drive = drives[0]
    surface = case["surface"]
    for key in ("advancing_angle", "receding_angle"):
        if key not in surface:
            fail(f"{args.case}: surface.{key} is not set (the estimate needs a window)")
    phases = {p["name"]: p for p in case["phases"]}
    main_phase = surface.get("main_phase", case["phases"][1]["name"])
    drops = [f for f in case["fill"] if f["phase"] == main_phase and f["shape"] == "circle"]
    if not drops:
        fail(f"{args.case}: no circular [[fill]] of the main phase {main_phase}")

    mu = phases[drive["phase"]]["viscosity"]
    period = case["domain"]["x_max"] - case["domain"]["x_min"]
    above, height = drive["above"], drive["height"]
    layer_speed = 4.0 * above * (height - above) / height**2  # V(above) / U
    area = math.pi * drops[0]["radius"] ** 2
    theta = math.radians(args.angle if args.angle is not None else surface["contact_angle"])
    sigma = surface["sigma"]
    hold = sigma * (math.cos(math.radians(surface["receding_angle"]))
                    - math.cos(math.radians(surface["advancing_angle"])))

    radius = math.sqrt(area / (theta - math.sin(theta) * math.cos(theta)))
    half_base = radius * math.sin(theta) if theta <= math.pi / 2 else radius
    centre = -radius * math.cos(theta)
    top = radius + centre
    if top >= above:
        fail(f"the cap ({top * 1e6:.1f} um high) reaches the driven layer at {above * 1e6:.1f} um")

    def cap(x):  # the cap's height above the floor at x (0 off the base)
        if abs(x) >= half_base:
            return 0.0
        return max(0.0, centre + math.sqrt(radius * radius - x * x))

    step = period / args.cells
    xs = [-period / 2 + (i + 0.5) * step for i in range(args.cells)]
    gaps = [above - cap(x) for x in xs]
    speed = 1.0  # D is linear in V: the drag per unit layer speed
    flux = speed / 2 * sum(h**-2 for h in gaps) / sum(h**-3 for h in gaps)
    shear = form = 0.0
    for x, h in zip(xs, gaps):
        if abs(x) < half_base:
            slope = 12 * mu * (speed * h / 2 - flux) / h**3
            shear += (mu * speed / h - h * slope / 2) * step
            form -= cap(x) * slope * step
    drag = (shear + form) * layer_speed  # per unit of the drive's peak speed U

    flat = mu * layer_speed / above * 2 * half_base
    print(f"cap: base {2 * half_base * 1e6:.1f} um, height {top * 1e6:.1f} um, "
          f"gap over it {(above - top) * 1e6:.1f} um; layer at {layer_speed:.3f} U")
    print(f"drag per unit U: {drag:.5f} N s/m^2 (wall shear {shear * layer_speed:.5f}, "
          f"form {form * layer_speed:.5f}); flux {flux / (speed * above / 2):.3f} of the "
          f"open channel's")
    print(f"window holds sigma (cos theta_R - cos theta_A) = {hold:.5f} N/m")
    print(f"U* = {hold / drag:.3f} m/s (flat plate, no blockage: {hold / flat:.2f} m/s)")


if __name__ == "__main__":
    main()
