#!/usr/bin/env python3
"""An independent reference of ltlc's closed loop, in NumPy, written from the formulas of
docs/navigation.md (§5.2 the normalised form, §5.9 the far-field gain) and docs/control.md
(§2 the blend, §3 the corrected fading, §6 the time model), not from the C++ code.

It shares nothing with the C++ implementation but the two inputs that are not the closed
loop: the spec in its JSON form (`ltlc spec --json`) and the synthesised Δ (`delta.json`
of `ltlc compile`). What it computes differently, on purpose:

* φ in plain complex arithmetic, and ∇φ by the complex-step derivative
  (∂φ/∂x_j = Im φ(x + i·h·e_j)/h, exact to rounding for h = 1e-30) instead of the
  analytic log-space gradient;
* the flow between samples by the classical fourth-order Runge–Kutta method with
  step doubling for the error control, instead of Dormand–Prince's embedded pair.

Scope: disk workspace, no obstacles, the `normalized` form, controllers given by
matrices, linear observers over x(R)/y(R), no timers: the paper's example
(specs/loizou2004.ltlc). Anything else raises NotImplementedError.

    closed_loop.py SPEC_JSON DELTA_JSON [--horizon T] [--tol E] [--csv OUT]

prints one line: the stop reason and time, the number of samples and the automaton's
transitions; --csv writes t, the positions, the state, the controller bits and φ per
sample.
"""

import argparse
import itertools
import json
import math
import sys

import numpy as np


def ramp(x, a, k):
    """s_k(x, a) = clamp((x − a)/k, 0, 1) (docs/control.md §2)."""
    return min(max((x - a) / k, 0.0), 1.0)


class Navigation:
    """φ of the normalised, saturated form (docs/navigation.md §5.2) for a disk workspace."""

    def __init__(self, spec):
        g = spec["global"]
        if g.get("navigation", "normalized") != "normalized":
            raise NotImplementedError("only the normalized navigation form")
        ws = spec["workspace"]
        if ws.get("shape", "disk") != "disk" or spec.get("obstacles"):
            raise NotImplementedError("only a disk workspace without obstacles")
        robots = spec["robots"]
        self.m = len(robots)
        self.r = np.array([rb["radius"] for rb in robots])
        self.goal = np.array([c for rb in robots for c in rb["goal"]])
        self.centre = np.array(ws["center"], dtype=float)
        self.wall = (ws["radius"] - self.r) ** 2
        self.k, self.lam, self.inv_h = g["k"], g["lambda"], 1.0 / g["h"]
        ds = g["saturation_distance"]
        self.pairs = list(itertools.combinations(range(self.m), 2))
        self.contact = np.array([(self.r[i] + self.r[j]) ** 2 for i, j in self.pairs])
        self.beta_s = ds * ds - self.contact
        n = len(self.pairs)
        # Relations: every non-empty subset of the pairs, as rows of a 0/1 matrix.
        self.members = np.array([[(R >> p) & 1 for p in range(n)] for R in range(1, 2 ** n)],
                                dtype=float)
        self.level = self.members.sum(axis=1).astype(int)
        self.level_count = np.bincount(self.level, minlength=n + 1)
        self.ln_G_far = 0.0
        self.ln_G_far = self.ln_relations(np.ones((1, n))).real[0]

    def ln_relations(self, bh):
        """ln Π_R g_R for the batch of saturated proximities bh (B × |P|)."""
        b = bh @ self.members.T                      # b_R = Σ_{p∈R} β̂_p
        lnb = np.log(b)
        out = np.zeros(b.shape[0], dtype=b.dtype)
        for l in range(1, len(self.level_count)):
            cols = self.level == l
            lb = lnb[:, cols]
            if self.level_count[l] == 1:
                ln_c = np.zeros_like(lb)             # empty complement: B_R = 1
            else:
                ln_c = (lb.sum(axis=1, keepdims=True) - lb) * self.inv_h
            d = ln_c - lb                            # ln(C_R/b_R)
            # ρ = b/(b + C) = 1/(1 + e^d), formed without overflow for either sign of d.
            big = d.real > 0
            e = np.exp(np.where(big, -d, d))
            rho = np.where(big, e / (1 + e), 1 / (1 + e))
            out = out + np.log(b[:, cols] + self.lam * rho).sum(axis=1)
        return out

    def phi(self, X, gamma_ref):
        """φ for a batch of stacked states X (B × 2m, real or complex); NaN outside F."""
        P = X.reshape(X.shape[0], self.m, 2)
        bh = []
        for p, (i, j) in enumerate(self.pairs):
            d = P[:, i, :] - P[:, j, :]
            z = ((d * d).sum(axis=1) - self.contact[p]) / self.beta_s[p]
            zc = np.where(z.real >= 1, 1.0, z)
            bh.append(1 - (1 - zc) ** 3)
        bh = np.stack(bh, axis=1)
        q = P - self.centre
        w = 1 - (q * q).sum(axis=2) / self.wall      # w_i
        ln_G_hat = self.ln_relations(bh) - self.ln_G_far + np.log(w).sum(axis=1)
        e = X - self.goal
        gamma_hat = (e * e).sum(axis=1) / gamma_ref
        a = self.k * np.log(gamma_hat)
        # ln(γ̂^k + Ĝ) = log-add-exp of k ln γ̂ and ln Ĝ.
        hi = np.where(a.real >= ln_G_hat.real, a, ln_G_hat)
        lo = np.where(a.real >= ln_G_hat.real, ln_G_hat, a)
        ln_sum = hi + np.log(1 + np.exp(lo - hi))
        return np.exp(np.log(gamma_hat) - ln_sum / self.k)

    def phi_grad(self, x, gamma_ref):
        n = x.size
        h = 1e-30
        X = np.tile(x.astype(complex), (n + 1, 1))
        X[1:] += 1j * h * np.eye(n)
        v = self.phi(X, gamma_ref)
        return v[0].real, v[1:].imag / h


class Controllers:
    """The secondary controllers u = −gain·(A x + s_B·B) on their rows' coordinates."""

    def __init__(self, spec, names):
        by_name = {c["predicate"]: c for c in spec["controllers"]}
        self.n = 2 * len(spec["robots"])
        self.items = []
        for name in names:
            c = by_name[name]
            if c.get("form", "matrix") != "matrix" or c.get("timer") is not None:
                raise NotImplementedError("only matrix controllers without timers")
            rows = c["rows"]
            self.items.append((np.array(rows["coordinates"], dtype=int),
                               np.array(rows["A"], dtype=float),
                               np.array(rows["B"], dtype=float), c["gain"],
                               c.get("offset_scale", 1.0)))

    def u2(self, active, x):
        u = np.zeros(self.n)
        for bit, (coords, A, B, gain, sb) in zip(active, self.items):
            if bit:
                np.add.at(u, coords, -gain * (A @ x + sb * B))
        return u


class Observers:
    """Linear observers Σ c·x(R)/y(R) + constant ⋈ 0."""

    def __init__(self, spec, names):
        index = {rb["name"]: k for k, rb in enumerate(spec["robots"])}
        by_name = {o["predicate"]: o for o in spec["observers"]}
        self.items = []
        for name in names:
            e = by_name[name]["expr"]
            if e.get("op") not in (">=", ">", "<=", "<") or "terms" not in e:
                raise NotImplementedError("only linear observers")
            terms = []
            for t in e["terms"]:
                v = t["variable"]
                if v["kind"] not in ("x", "y"):
                    raise NotImplementedError("observer variable " + v["kind"])
                terms.append((t["coefficient"], 2 * index[v["robot"]] + (v["kind"] == "y")))
            self.items.append((e["op"], terms, e["constant"]))

    def __call__(self, x):
        out = []
        for op, terms, const in self.items:
            s = sum(c * x[i] for c, i in terms) + const
            out.append({">=": s >= 0, ">": s > 0, "<=": s <= 0, "<": s < 0}[op])
        return out


class Supervisor:
    """Δ of delta.json with the lookahead of docs/synthesis.md (free controllers take the
    successor's values under the same observations)."""

    def __init__(self, delta):
        self.obs_names = delta["observations"]
        self.ctrl_names = delta["controllers"]
        self.states = {s["id"]: s for s in delta["states"]}
        self.state = delta["initial"]

    def entry(self, state, obs):
        for e in self.states[state]["entries"]:
            if all(e["observations"][n] == obs[k] for k, n in enumerate(self.obs_names)
                   if n in e["observations"]):
                return e["choice"]
        raise RuntimeError("no entry of state %d for %s" % (state, obs))

    def step(self, obs):
        c = self.entry(self.state, obs)
        vec = list(c["controllers"])
        nxt = c["successor"]
        if c["free"]:
            ahead = self.entry(nxt, obs)["controllers"]
            for name in c["free"]:
                k = self.ctrl_names.index(name)
                vec[k] = ahead[k]
        here = self.states[self.state]["name"]
        self.state = nxt
        return here, vec


def rk4(f, t, x, h):
    a = f(t, x)
    b = f(t + h / 2, x + h / 2 * a)
    c = f(t + h / 2, x + h / 2 * b)
    d = f(t + h, x + h * c)
    return x + h / 6 * (a + 2 * b + 2 * c + d)


def integrate(f, t, x, span, tol, max_steps_hint):
    """x(t + span) by RK4 with step doubling: a step is accepted when the full step and
    two half steps agree within tol (the half steps, extrapolated, are kept). The blend's
    ramps make the right-hand side only Lipschitz at their corners, where a fixed step
    loses accuracy; the error control shrinks the step there."""
    end = t + span
    h = span / max(1, max_steps_hint)
    while end - t > 1e-15:
        h = min(h, end - t)
        full = rk4(f, t, x, h)
        half = rk4(f, t + h / 2, rk4(f, t, x, h / 2), h / 2)
        err = float(np.abs(full - half).max()) / 15
        if err <= tol or h < 1e-9:
            x = half + (half - full) / 15
            t += h
            h *= min(4.0, 0.9 * (tol / err) ** 0.2) if err > 0 else 4.0
        else:
            h *= max(0.1, 0.9 * (tol / err) ** 0.2)
    return x


def simulate(spec, delta, horizon=None, substeps=1, tol_abs=1e-10):
    nav = Navigation(spec)
    sup = Supervisor(delta)
    ctrl = Controllers(spec, sup.ctrl_names)
    obsv = Observers(spec, sup.obs_names)
    g, sim = spec["global"], spec["simulation"]
    k1, eps1, eps2, eps3 = g["gain"], g["eps1"], g["eps2"], g["eps3"]
    rate = g.get("far_field_rate", 0.0)
    ts, tol = sim["sampling_period"], sim["goal_tolerance"]
    horizon = sim["horizon"] if horizon is None else horizon
    x = np.array([c for rb in spec["robots"] for c in rb["start"]], dtype=float)
    e0 = x - nav.goal
    gamma_ref = float(e0 @ e0) or 1.0

    # The fader (docs/control.md §3): u⁻ is the faded signal applied just before the set
    # of active controllers changed, t_tr the time of that change.
    fade = {"active": None, "t_tr": None, "u_minus": None}

    def u2_star(t, active, x):
        u2 = ctrl.u2(active, x)
        if fade["t_tr"] is None:
            return u2
        tau = t - fade["t_tr"]
        w_old, w_new = ramp(eps3 - tau, 0.0, eps3), ramp(tau, 0.0, eps3)
        return u2 if w_old == 0 else w_old * fade["u_minus"] + w_new * u2

    def rhs(t, x, active):
        phi, grad = nav.phi_grad(x, gamma_ref)
        us = u2_star(t, active, x)
        g2, p = float(grad @ grad), float(us @ grad)
        budget = k1 * g2 - eps1 / 2
        c1 = ramp(budget, eps1 / 2, eps1 / 2)
        c2m, c2p = ramp(-p, 0.0, eps2), ramp(p, 0.0, eps2)
        c2p_c3 = 0.0
        if p > 0 and c1 > 0:
            c2p_c3 = c2p * (1.0 if budget >= p else max(budget, 0.0) / p)
        beta = c1 * (c2m + c2p_c3)
        sigma = 1.0
        if rate > 0:  # docs/navigation.md §5.9
            w = 1.0 if not us.any() else (ramp(phi, 0.99, 0.01) if phi > 0.99 else 0.0)
            floor = rate * float(np.linalg.norm(x - nav.goal)) * w
            if floor > 0:
                sigma = max(1.0, floor / (k1 * math.sqrt(g2) + 1e-9 * floor))
        return -k1 * sigma * grad + beta * us, phi

    rows, transitions = [], []
    k = 0
    reason = "horizon"
    while True:
        t = k * ts
        obs = obsv(x)
        prev_state = sup.state
        name, vec = sup.step(obs)
        if sup.state != prev_state:
            transitions.append((t, name, sup.states[sup.state]["name"]))
        phi, _ = nav.phi_grad(x, gamma_ref)
        rows.append((t, x.copy(), name, vec, phi))
        if all(np.hypot(*(x - nav.goal).reshape(-1, 2).T) <= tol):
            reason = "converged"
            break
        if t >= horizon - 1e-12:
            break
        if fade["active"] is None:
            fade["active"] = vec
        elif vec != fade["active"]:
            fade["u_minus"] = u2_star(t, fade["active"], x)
            fade["t_tr"] = t
            fade["active"] = vec
        x = integrate(lambda tt, xx: rhs(tt, xx, vec)[0], t, x, ts, tol_abs, substeps)
        k += 1
    return reason, rows, transitions


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("spec_json")
    ap.add_argument("delta_json")
    ap.add_argument("--horizon", type=float)
    ap.add_argument("--substeps", type=int, default=1,
                    help="initial steps per sampling interval (the error control adapts them)")
    ap.add_argument("--tol", type=float, default=1e-10,
                    help="absolute local error per step (step doubling)")
    ap.add_argument("--csv")
    a = ap.parse_args()
    with open(a.spec_json) as f:
        spec = json.load(f)
    with open(a.delta_json) as f:
        delta = json.load(f)
    reason, rows, transitions = simulate(spec, delta, a.horizon, a.substeps, a.tol)
    print("%s at t = %.2f s, %d samples, transitions %s" %
          (reason, rows[-1][0], len(rows),
           ", ".join("%s->%s at %.2f s" % (f, to, t) for t, f, to in transitions) or "none"))
    if a.csv:
        with open(a.csv, "w") as f:
            m = len(spec["robots"])
            f.write("t," + ",".join("%s_%d" % (c, i) for i in range(m) for c in "xy") +
                    ",state," + ",".join(delta["controllers"]) + ",phi\n")
            for t, x, name, vec, phi in rows:
                f.write("%r,%s,%s,%s,%r\n" % (t, ",".join(repr(float(v)) for v in x), name,
                                              ",".join(str(int(b)) for b in vec), phi))
    return 0


if __name__ == "__main__":
    sys.exit(main())
