#!/usr/bin/env python3
"""Writes particles.csv for the drop demo: 2,000 spheres on a 48 um lattice, diameters from the
log-normal fit of the reference powder (median 31.5 um, sigma_ln 0.24) truncated to [15, 44] um by
resampling, small random velocities. Deterministic (seed 2024). Standard library only."""
import math
import random

rng = random.Random(2024)
spacing, nx, ny, nz, z0 = 48e-6, 20, 10, 10, 60e-6
with open("particles.csv", "w") as out:
    out.write("id,x,y,z,diameter,vx,vy,vz\n")
    pid = 0
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                pid += 1
                while True:
                    d = 31.5e-6 * math.exp(0.24 * rng.gauss(0.0, 1.0))
                    if 15e-6 <= d <= 44e-6:
                        break
                v = [rng.uniform(-0.02, 0.02) for _ in range(3)]
                x, y, z = (i + 0.5) * spacing, (j + 0.5) * spacing, z0 + k * spacing
                out.write(f"{pid},{x:.9e},{y:.9e},{z:.9e},{d:.9e},{v[0]:.6e},{v[1]:.6e},{v[2]:.6e}\n")
