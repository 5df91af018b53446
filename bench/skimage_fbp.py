"""Times scikit-image's iradon on the thesis stack: 232 binary sinograms of
309 detectors x 36 views over 360 degrees (ramp, linear, circle=True), the
same synthetic off-axis cylinder as wasm-core/recon/examples/fbp_stack.rs,
one call per slice; and its radon, one call per slice, on 232 off-axis
discs of 309 x 309 (bench/run.mjs makes the same ones).
Prints JSON on stdout: {"seconds": ..., "cpu_seconds": ..., "radon_seconds": ..., ...}
(cpu_seconds: the iradon loop's processor time, which other work on a
shared machine does not inflate the way it does the wall time)."""
import json
import time

import numpy as np
import skimage
from skimage.transform import iradon, radon

SLICES, N_DET, VIEWS = 232, 309, 36


def sinogram(z):
    r = 40.0 + 60.0 * (z / SLICES)
    cx, cy = 18.0, -11.0
    th = np.deg2rad(np.arange(VIEWS) * 10.0)
    p = cx * np.cos(th) + cy * np.sin(th) + N_DET // 2
    d = np.arange(N_DET)[:, None]
    return (np.abs(d - p[None, :]) <= r).astype(np.float64)


def disc(z):
    r = 40.0 + 60.0 * (z / SLICES)
    c = N_DET // 2
    i, j = np.mgrid[0:N_DET, 0:N_DET]
    return (((j - c - 18.0) ** 2 + (i - c + 11.0) ** 2) <= r * r).astype(np.float64)


def main():
    theta = np.arange(VIEWS) * 360.0 / VIEWS
    sinos = [sinogram(z) for z in range(SLICES)]
    start = time.perf_counter()
    cpu = time.process_time()
    checksum = 0.0
    for s in sinos:
        rec = iradon(s, theta=theta, filter_name="ramp", interpolation="linear", circle=True)
        checksum += rec[N_DET // 2, N_DET // 2]
    seconds = time.perf_counter() - start
    cpu_seconds = time.process_time() - cpu
    images = [disc(z) for z in range(SLICES)]
    start = time.perf_counter()
    radon_checksum = 0.0
    for img in images:
        radon_checksum += radon(img, theta=theta, circle=True).sum()
    radon_seconds = time.perf_counter() - start
    print(json.dumps({"seconds": round(seconds, 3), "cpu_seconds": round(cpu_seconds, 3), "slices": SLICES, "n_det": N_DET,
                      "views": VIEWS, "checksum": round(checksum, 6),
                      "radon_seconds": round(radon_seconds, 3), "radon_checksum": round(radon_checksum, 3),
                      "skimage": skimage.__version__}))


if __name__ == "__main__":
    main()
