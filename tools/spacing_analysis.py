#!/usr/bin/env python3
"""spacing_analysis.py [--headways 0,0.5,1,2] [--tau-base S] [--latency S]: `./convoy bench spacing-analysis`.

The linearised gap dynamics of one follower behind the vehicle ahead (docs/spacing.md), from the
parameters in the config files, and the string-stability gain sup_w |Gamma(jw)| for each time headway
h, with the smallest h that makes it <= 1 (found by bisection):

  planner   published point P from the leader's position X_a: its speed is the low-pass v_f of the
            leader's crumb speed (Eq 4.7, w_c = 2 pi cutoff_hz), which comes a crumb delay d late (Eq 4.6
            measures over the last crumb interval: on average half of it plus the wait for the next crumb),
            plus the catch-up g (T - P) towards the thesis's point T = X_a - d0 - h v, v the follower's
            speed low-passed at w_v = 2 pi headway_speed_cutoff_hz:
              s P = e^{-d s} s w_c / (s + w_c) X_a + g (X_a - h s w_v / (s + w_v) X - P)
  control   path_frame_smc along the path: v_cmd = s P + (k_p + k_i / s)(P - X) with k_p = lambda_x + k_x /
            epsilon_x, k_i = lambda_x k_x / epsilon_x (the integral sliding surface in its linear band)
  base      v = e^{-theta s} / (tau_b s + 1) v_cmd: the loop latency theta and the base's lag tau_b
  =>        X / X_a = Gamma(s) = G H_p / (1 + G h g s w_v / ((s + g)(s + w_v))), G the controller and base
Gap errors propagate down a homogeneous convoy with Gamma too; string stable iff sup |Gamma| <= 1.
"""
import argparse
import math
import os
import sys

import numpy as np
import yaml  # Debian's python3-yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
K_TOL = 1e-3  # gain above 1 that counts as 1 (the frequency grid's resolution)


def config():
    with open(os.path.join(ROOT, "convoy_planner", "config", "default.yaml")) as f:
        planner = yaml.safe_load(f)
    with open(os.path.join(ROOT, "convoy_control", "config", "default.yaml")) as f:
        control = yaml.safe_load(f)
    return planner, control


def gamma(w, h, wc, g, kp, ki, tau_b, theta, crumb_delay, wv):
    """Gamma(jw) of the module text (w > 0, rad/s)."""
    s = 1j * w
    pb = np.exp(-theta * s) / (tau_b * s + 1.0)
    c = kp + ki / s
    # X = pb / s * (s P + c (P - X))  =>  X (s + pb c) = pb (s + c) P
    g_ctrl = pb * (s + c) / (s + pb * c)
    hp = (np.exp(-crumb_delay * s) * s * wc / (s + wc) + g) / (s + g)
    # the headway's speed is the follower's, low-passed at w_v (headway_speed_cutoff_hz)
    return g_ctrl * hp / (1.0 + g_ctrl * h * g * s / (s + g) * wv / (s + wv))


def peak(h, **kw):
    w = np.logspace(-3, 2, 20000)
    m = np.abs(gamma(w, h, **kw))
    i = int(np.argmax(m))
    return float(m[i]), float(w[i])


def main():
    planner, control = config()
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--headways", default="0,0.5,1,1.5,2,3")
    ap.add_argument("--tau-base", type=float, default=0.2,
                    help="the base's speed lag, s (a 0.3 m/s^2 ramp behaves as ~0.2 s at these speed steps)")
    ap.add_argument("--latency", type=float, default=0.07 + 1.0 / 30.0,
                    help="loop latency, s (pipeline_latency_s 0.07 + one camera frame)")
    ap.add_argument("--crumb-delay", type=float, default=1.0,
                    help="delay of the crumb speed v_f, s (1 Hz crumbs: half an interval of averaging plus up to one "
                         "of waiting; 0: a continuous speed measurement)")
    opts = ap.parse_args()
    kw = dict(wc=2.0 * math.pi * float(planner["cutoff_hz"]), g=float(planner["catchup_gain_per_s"]),
              kp=float(control["lambda_x"]) + float(control["k_x"]) / float(control["epsilon"]),
              ki=float(control["lambda_x"]) * float(control["k_x"]) / float(control["epsilon"]),
              tau_b=opts.tau_base, theta=opts.latency, crumb_delay=opts.crumb_delay,
              wv=2.0 * math.pi * float(planner["headway_speed_cutoff_hz"]))
    print("model: w_c %.3f rad/s, catch-up g %.2f 1/s, k_p %.2f 1/s, k_i %.2f 1/s^2, tau_b %.3f s, theta %.3f s, "
          "crumb delay %.2f s" % (kw["wc"], kw["g"], kw["kp"], kw["ki"], kw["tau_b"], kw["theta"], kw["crumb_delay"]))
    print("| h [s] | sup |Gamma(jw)| | at w [rad/s] |")
    print("|---|---|---|")
    for h in [float(x) for x in opts.headways.split(",")]:
        m, w = peak(h, **kw)
        print("| %g | %.4f | %.3f |" % (h, m, w))
    # the smallest h on a 0.01 s grid whose gain stays within kTol of 1 (|Gamma(0)| = 1 exactly; the
    # filtered headway term can leave a hair above 1 at low frequency)
    stable = [h / 100.0 for h in range(0, 1001) if peak(h / 100.0, **kw)[0] <= 1.0 + K_TOL]
    if not stable:
        print("no h <= 10 s makes the model string stable (gain <= 1 + %g)" % K_TOL)
        return 1
    print("smallest string-stable headway of the model: h = %.2f s (gain <= 1 + %g)" % (stable[0], K_TOL))
    return 0


if __name__ == "__main__":
    sys.exit(main())
