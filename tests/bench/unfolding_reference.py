#!/usr/bin/env python3
"""Reference timing for bench_projection: scan unfolding + five-channel range image in numpy,
the way the Python reference implementations do it (REFERENCE.md section 2: yaw drop > 310
degrees starts a row, u = floor(0.5 (1 - phi/pi) W), closest point per pixel by writing points
far to near). Written for LPS Studio to time the same scan on the same machine; not a port.

  /usr/bin/python3 tests/bench/unfolding_reference.py [SCAN.bin] [--repetitions 50]
"""
import argparse
import os
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_SCAN = os.path.join(HERE, "..", "..", "..", "shared", "data", "semantickitti",
                            "sequences", "00", "velodyne", "000000.bin")


def unfold_and_project(points, width=2048, height=64, jump_degrees=310.0):
    """Kept lean so that the reference is not slowed by avoidable numpy work (contiguous
    coordinate arrays, float32, no degree conversion)."""
    x, y, z, remission = np.ascontiguousarray(points.T)
    phi = np.arctan2(y, x)
    yaw = np.where(phi < 0, phi + np.float32(2 * np.pi), phi)
    starts_row = np.empty(len(points), dtype=np.int32)
    starts_row[0] = 0
    np.greater(yaw[:-1] - yaw[1:], np.float32(np.radians(jump_degrees)), out=starts_row[1:])
    row = np.cumsum(starts_row)
    col = np.clip((0.5 * (1.0 - phi / np.float32(np.pi)) * width).astype(np.int32), 0, width - 1)
    depth = np.sqrt(x * x + y * y + z * z)
    far_to_near = np.argsort(depth)[::-1]
    r, c = row[far_to_near], col[far_to_near]
    inside = r < height
    r, c, order = r[inside], c[inside], far_to_near[inside]
    image = np.zeros((5, height, width), dtype=np.float32)
    pixel = r * width + c
    for channel, values in enumerate((depth, remission, x, y, z)):
        image[channel].reshape(-1)[pixel] = values[order]
    return image, row, col


def spherical_projection(points, width=2048, height=64, fov_up=3.0, fov_down=-25.0):
    """RangeNet++-style spherical projection, for the second reference figure of the issue."""
    up, down = np.radians(fov_up), np.radians(fov_down)
    fov = abs(up) + abs(down)
    depth = np.linalg.norm(points[:, :3], axis=1)
    x, y, z = points[:, 0], points[:, 1], points[:, 2]
    yaw = -np.arctan2(y, x)
    pitch = np.arcsin(z / depth)
    u = np.clip(np.floor(0.5 * (yaw / np.pi + 1.0) * width), 0, width - 1).astype(np.int32)
    v = np.clip(np.floor((1.0 - (pitch + abs(down)) / fov) * height), 0, height - 1).astype(np.int32)
    far_to_near = np.argsort(depth)[::-1]
    image = np.zeros((5, height, width), dtype=np.float32)
    for channel, values in enumerate((depth, points[:, 3], x, y, z)):
        image[channel, v[far_to_near], u[far_to_near]] = values[far_to_near]
    return image


def time_ms(function, repetitions):
    """Median wall and CPU time of one call, like Google Benchmark's Time and CPU columns."""
    wall, cpu = [], []
    for _ in range(repetitions):
        start_wall, start_cpu = time.perf_counter(), time.process_time()
        function()
        wall.append((time.perf_counter() - start_wall) * 1000.0)
        cpu.append((time.process_time() - start_cpu) * 1000.0)
    return np.median(wall), np.median(cpu)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("scan", nargs="?", default=DEFAULT_SCAN)
    parser.add_argument("--repetitions", type=int, default=50)
    args = parser.parse_args()
    points = np.fromfile(args.scan, dtype=np.float32).reshape(-1, 4)
    image, row, _ = unfold_and_project(points)
    print(f"{len(points)} points, {row.max() + 1} rows, "
          f"{np.count_nonzero(image[0])} occupied pixels; numpy {np.__version__}")
    for name, function in (("unfolding + range image", lambda: unfold_and_project(points)),
                           ("spherical projection", lambda: spherical_projection(points))):
        wall, cpu = time_ms(function, args.repetitions)
        print(f"numpy {name}: median wall {wall:.1f} ms, CPU {cpu:.1f} ms "
              f"({args.repetitions} repetitions)")


if __name__ == "__main__":
    main()
