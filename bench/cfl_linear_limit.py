#!/usr/bin/env python3
"""The leapfrog's linear stability limit for the SPH elastic wave (docs/method.md §17).

A plane wave on the square lattice of spacing dx sees, in place of k, the discrete gradient's
symbol g(k) = sum_j V_j grad W(r_j) sin(k . r_j) (V_j = dx^2), so its frequency is
omega = c_p |g(k)|, and the kick-drift-kick leapfrog is stable while omega dt < 2: with
dt = C h / c_p, C < 2 / (h max_k |g(k)|). Prints that bound for both kernels of §2.
"""
import math


def cubic_spline_slope(r, h):
    q = r / h
    sigma = 10.0 / (7.0 * math.pi * h * h)
    if q < 1.0:
        return sigma * (-3.0 * q + 2.25 * q * q) / h
    if q < 2.0:
        return -sigma * 0.75 * (2.0 - q) ** 2 / h
    return 0.0


def wendland_c2_slope(r, h):
    q = r / h
    sigma = 7.0 / (4.0 * math.pi * h * h)
    return -sigma * 5.0 * q * (1.0 - q / 2.0) ** 3 / h if q < 2.0 else 0.0


def courant_limit(slope, h_over_dx, samples=120):
    dx, h = 1.0, h_over_dx
    n = int(2.0 * h) + 1
    neighbours = [(i, j) for i in range(-n, n + 1) for j in range(-n, n + 1)
                  if 0.0 < math.hypot(i, j) < 2.0 * h]
    largest = 0.0
    for a in range(samples + 1):  # the irreducible wedge 0 <= ky <= kx <= pi / dx
        for b in range(a + 1):
            kx, ky = math.pi * a / samples, math.pi * b / samples
            gx = gy = 0.0
            for x, y in neighbours:
                r = math.hypot(x, y)
                f = slope(r, h) / r * dx * dx * math.sin(kx * x + ky * y)
                gx, gy = gx + f * x, gy + f * y
            largest = max(largest, math.hypot(gx, gy))
    return 2.0 / (h * largest)


if __name__ == "__main__":
    for name, slope in (("cubic_spline", cubic_spline_slope), ("wendland_c2", wendland_c2_slope)):
        for h_over_dx in (1.2, 1.3, 1.5):
            print(f"{name} h/dx = {h_over_dx}: C < {courant_limit(slope, h_over_dx):.2f}")
