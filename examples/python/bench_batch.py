"""Benchmark of plumbago.batch on a Dask LocalCluster (not a test): the church's turntable,
12 views at 512 px, on 2 worker processes against 1, each worker's PoCL device held to one
thread (POCL_MAX_PTHREAD_COUNT=1; the device config string has no thread setting), then with
unrestricted devices. Cluster start and the workers' first program builds are timed apart
from the batch. Needs the dask extra (pip install '.[dask]').

    python examples/python/bench_batch.py [--views 12] [--size 512] [--json out.json]
"""
import argparse
import json
import os
import sys
import time

import numpy as np

import plumbago
from plumbago import batch

HERE = os.path.dirname(os.path.abspath(__file__))


def warm(job):
    """A small render on the worker: opens its cached device and builds the programs."""
    r = batch.render_job(job)
    return plumbago.default_device().compute_units if r.ok else -1


def measure(jobs, workers, device_threads, threads_per_worker=1):
    t0 = time.perf_counter()
    cluster, client = batch.local_cluster(workers, threads_per_worker, device_threads, dashboard_address=None)
    try:
        client.wait_for_workers(workers)
        started = time.perf_counter() - t0
        tiny = batch.Job("warm", jobs[0].scene, jobs[0].base_dir, size=64, paper_mm=12.8).with_models()
        units = sorted(client.run(warm, tiny).values())
        warmed = time.perf_counter() - t0 - started
        t1 = time.perf_counter()
        results = batch.run(jobs, None, client=client, arrays=True)
        wall = time.perf_counter() - t1
    finally:
        client.close()
        cluster.close()
    failed = [r.name for r in results if not r.ok]
    assert not failed, failed
    return {"workers": workers, "device_threads": device_threads or "all", "compute_units": units,
            "start_s": round(started, 2), "warm_s": round(warmed, 2), "batch_s": round(wall, 2),
            "per_render_s": round(sum(r.seconds for r in results) / len(results), 3),
            "images": [r.image for r in results]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--views", type=int, default=12)
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--scene", default=os.path.join(HERE, "..", "scenes", "church.json"))
    ap.add_argument("--json", help="write the figures here")
    args = ap.parse_args()
    jobs = batch.turntable_jobs(args.scene, views=args.views, size=args.size)
    load_before = os.getloadavg()
    runs = [measure(jobs, 2, 1), measure(jobs, 1, 1), measure(jobs, 2, None), measure(jobs, 1, None)]
    load_after = os.getloadavg()
    same = all(np.array_equal(a, b) for r in runs[1:] for a, b in zip(runs[0]["images"], r["images"]))
    print(f"{args.views} turntable views of {os.path.basename(args.scene)} at {args.size} px, "
          f"{os.cpu_count()} CPUs, load average {load_before[0]:.2f} before, {load_after[0]:.2f} after")
    print("| workers | device threads | compute units | cluster start | warm-up | batch wall | mean render |")
    print("|---|---|---|---|---|---|---|")
    for r in runs:
        print(f"| {r['workers']} | {r['device_threads']} | {r['compute_units']} | {r['start_s']} s | "
              f"{r['warm_s']} s | {r['batch_s']} s | {r['per_render_s']} s |")
    print(f"speed-up of 2 workers over 1, one thread each: {runs[1]['batch_s'] / runs[0]['batch_s']:.2f}x; "
          f"unrestricted: {runs[3]['batch_s'] / runs[2]['batch_s']:.2f}x")
    print(f"images identical in every configuration: {same}")
    if args.json:
        # through the library's writer: a temporary beside the target, renamed over it
        plumbago.write_file(args.json, json.dumps(
            {"views": args.views, "size": args.size, "cpus": os.cpu_count(),
             "load_before": load_before, "load_after": load_after, "identical": same,
             "runs": [{k: v for k, v in r.items() if k != "images"} for r in runs]}, indent=1) + "\n")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
