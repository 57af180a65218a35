"""Batches of renders: many scenes, models or turntable views, locally or on a Dask cluster.

    from plumbago import batch
    jobs = batch.turntable_jobs("examples/scenes/church.json", views=12, size=512)
    results = batch.run(jobs, "out/")                    # here, one after the other
    from distributed import Client
    results = batch.run(jobs, "out/", client=Client("tcp://scheduler:8786"))

Each task is one whole render on a worker, with a device the worker process opens once and
keeps (plumbago.default_device). A task that fails (a bad scene, a worker that died) becomes an
entry with its error; the others' results are kept. run() writes each image and an index.json
into the output folder. The model files are sent with the tasks, so workers need no shared
file system. The command line form is ``python -m plumbago.batch``; docs/python.md tells how to
run it on a cluster.
"""

from __future__ import annotations

import copy
import hashlib
import json
import os
import socket
import sys
import tempfile
import time
from dataclasses import asdict, dataclass, field
from typing import Any, Callable, Iterable, Mapping, Optional, Sequence, Union

import numpy as np

from .. import _core
from .._core import PathLike
from .._render import read_file, render_paper, scan, write_file, write_image
from ..errors import Error

# the library's caps (docs/scenes.md, limits): a scene's JSON and a model file
_MAX_SCENE_BYTES = 64 << 20
_MAX_MODEL_BYTES = 1 << 30

__all__ = ["Job", "Result", "scene_jobs", "turntable_jobs", "render_job", "run", "write_index", "local_cluster", "cli"]

FORMATS = ("png", "tif", "tiff", "exr")


@dataclass
class Job:
    """One render: a scene (the JSON object of docs/scenes.md) with the folder its relative
    model path is read from, and the overrides of plumbago.render (0 / -1: the scene's)."""

    name: str
    scene: Union[dict[str, Any], str]  # a scene object, or a scene or model file
    base_dir: Optional[str] = None
    size: int = 0  # the output's pixels on its longest side
    dpi: float = 0.0
    seed: int = -1
    paper_mm: float = 0.0  # the paper's longest side in mm
    models: dict[str, bytes] = field(default_factory=dict, repr=False)  # shipped model files

    def with_models(self) -> "Job":
        """A copy that carries its model file's bytes, for workers without this file system."""
        model = self.scene.get("model") if isinstance(self.scene, dict) else None
        if not isinstance(model, str) or self.models:
            return self
        path = model if os.path.isabs(model) or self.base_dir is None else os.path.join(self.base_dir, model)
        try:
            data = read_file(path, _MAX_MODEL_BYTES)
        except Error:
            return self  # the worker reports the missing model as the render's error
        job = copy.deepcopy(self)
        name = os.path.basename(path)
        job.scene["model"], job.models, job.base_dir = name, {name: data}, None
        return job


@dataclass
class Result:
    """The outcome of one job: ok with its image (file and/or array) and report (the JSON form
    of plumbago.RenderReport), or not ok with error = {"type", "code", "message"}."""

    name: str
    ok: bool
    seconds: float = 0.0
    worker: str = ""
    file: Optional[str] = None
    image: Optional[np.ndarray] = field(default=None, repr=False)
    data: Optional[bytes] = field(default=None, repr=False)  # the encoded image, on its way back
    report: Optional[dict[str, Any]] = field(default=None, repr=False)
    error: Optional[dict[str, Any]] = None

    def entry(self) -> dict[str, Any]:
        """The result's entry in index.json (no image data)."""
        d = {k: v for k, v in asdict(self).items() if k not in ("image", "data")}
        if self.file:
            d["file"] = os.path.basename(self.file)  # beside index.json
        return {k: v for k, v in d.items() if v is not None}


def _load_scene(scene: Union[PathLike, Mapping[str, Any]]) -> tuple[str, Union[dict[str, Any], str], Optional[str]]:
    """(name, scene, base folder) of a scene file, an OBJ model or a scene dict. A scene file
    that cannot be read stays a path: rendering it reports the library's error for that job."""
    if isinstance(scene, Mapping):
        return str(scene.get("title", "scene")), copy.deepcopy(dict(scene)), os.getcwd()
    path = os.path.abspath(os.fspath(scene))
    stem = os.path.splitext(os.path.basename(path))[0]
    if path.lower().endswith(".obj"):
        return stem, {"model": path}, os.path.dirname(path)
    try:
        obj = json.loads(read_file(path, _MAX_SCENE_BYTES).decode("utf-8"))
    except (Error, ValueError):
        return stem, path, None
    return stem, obj if isinstance(obj, dict) else path, os.path.dirname(path)


def _unique(names: Sequence[str]) -> list[str]:
    seen: dict[str, int] = {}
    out = []
    for n in names:
        k = seen.get(n, 0)
        seen[n] = k + 1
        out.append(n if k == 0 else f"{n}-{k + 1}")
    return out


def scene_jobs(scenes: Iterable[Union[PathLike, Mapping[str, Any]]], size: int = 0, dpi: float = 0.0,
               seed: int = -1, paper_mm: float = 0.0) -> list[Job]:
    """One job per scene file, OBJ model (drawn with the default scene) or scene dict, named
    after its file."""
    loaded = [_load_scene(s) for s in scenes]
    names = _unique([n for n, _, _ in loaded])
    return [Job(n, obj, base, size, dpi, seed, paper_mm) for n, (_, obj, base) in zip(names, loaded)]


def turntable_jobs(scene: Union[PathLike, Mapping[str, Any]], views: int = 12, start: float = 0.0,
                   size: int = 0, dpi: float = 0.0, seed: int = -1, paper_mm: float = 0.0) -> list[Job]:
    """`views` renders of one scene or model with the camera's azimuth swept around the model,
    start, start + 360/views, ... degrees (the automatic camera; the light keeps its place
    relative to the camera unless the scene puts it in the world)."""
    if views < 1:
        raise ValueError("a turntable needs at least one view")
    name, obj, base = _load_scene(scene)
    if not isinstance(obj, dict):
        raise ValueError(f"{obj}: not a readable scene file")
    cam = obj.get("camera", {})
    if not isinstance(cam, dict) or "eye" in cam:
        raise ValueError(f"{name}: a turntable moves the automatic camera; this scene's camera is explicit")
    jobs = []
    for k in range(views):
        az = start + 360.0 * k / views
        view = copy.deepcopy(obj)
        view.setdefault("camera", {})["azimuth"] = az
        jobs.append(Job(f"{name}-az{az:05.1f}", view, base, size, dpi, seed, paper_mm))
    return jobs


# ---- on the worker ---------------------------------------------------------------------------

def _where() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def _model_dir(models: Mapping[str, bytes]) -> str:
    """A folder of this process holding the shipped model files (kept for later tasks)."""
    h = hashlib.sha256()
    for name in sorted(models):
        h.update(name.encode() + b"\0" + models[name])
    folder = os.path.join(tempfile.gettempdir(), f"plumbago-models-{os.getpid()}", h.hexdigest()[:16])
    os.makedirs(folder, exist_ok=True)
    for name, data in models.items():
        target = os.path.join(folder, os.path.basename(name))
        if not os.path.exists(target):
            write_file(target, data)
    return folder


def _error(e: BaseException) -> dict[str, Any]:
    return {"type": type(e).__name__, "code": getattr(e, "code", None) if isinstance(e, Error) else None,
            "message": getattr(e, "message", None) or str(e)}


def render_job(job: Job, image_format: str = "png", array: bool = False, device: Optional[str] = None) -> Result:
    """Renders one job in this process on its cached device (plumbago.default_device(device));
    returns the encoded image (and the intensity array if `array`), or the error. Never raises
    for a failed render."""
    t0 = time.perf_counter()
    try:
        dev = _core.default_device(device)
        base = _model_dir(job.models) if job.models else job.base_dir
        paper, report = render_paper(job.scene, device=dev, size=job.size, dpi=job.dpi, seed=job.seed,
                                     paper_mm=job.paper_mm, base_dir=base)
        with paper:
            scanned = scan(paper.intensity(), report.output_width, report.output_height)
            image = scanned if array else None
            with tempfile.TemporaryDirectory(prefix="plumbago-") as tmp:
                out = os.path.join(tmp, f"image.{image_format}")
                write_image(out, scanned)
                data = read_file(out)
        return Result(job.name, True, time.perf_counter() - t0, _where(), image=image, data=data,
                      report=report.to_dict())
    except Exception as e:  # every failure is this job's entry
        return Result(job.name, False, time.perf_counter() - t0, _where(), error=_error(e))


# ---- on the client ---------------------------------------------------------------------------

ProgressFn = Callable[[int, int, Result], Any]


class _Bar:
    """progress=True: on a terminal, a tqdm bar with the count, the rate and the time left (ETA);
    elsewhere (stderr redirected to a file or a pipe) one plain line per result, no carriage
    returns or escape codes, so a log reads as text."""

    def __init__(self, total: int, stream: Any = None):
        self.stream = stream if stream is not None else sys.stderr
        isatty = getattr(self.stream, "isatty", None)
        self.bar = None
        if isatty is not None and isatty():
            from tqdm import tqdm

            self.bar = tqdm(total=total, file=self.stream, unit="render", dynamic_ncols=True)

    def __call__(self, done: int, total: int, r: Result) -> None:
        mark = "ok" if r.ok else "FAILED"
        if self.bar is not None:
            self.bar.set_postfix_str(f"{r.name} {mark}", refresh=False)
            self.bar.update(done - self.bar.n)
        else:
            self.stream.write(f"{done}/{total} {r.name} {mark} ({r.seconds:.2f} s)\n")
            self.stream.flush()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def run(jobs: Sequence[Job], out_dir: Optional[PathLike] = None, *, client: Any = None,
        device: Optional[str] = None, image_format: str = "png", arrays: bool = False,
        progress: Union[bool, ProgressFn, None] = None, ship_models: Optional[bool] = None,
        retries: int = 0) -> list[Result]:
    """Renders every job and returns their results in the jobs' order.

    out_dir: where each image (<name>.<image_format>) and index.json go (None: nowhere).
    client: a dask.distributed Client: one task per job on its workers (else here, in order).
    device: the workers' device config (None: $PLUMBAGO_DEVICE on the worker, else "auto").
    arrays: also return each intensity as a numpy array (Result.image).
    progress: True for a bar on stderr (tqdm, with the time left, on a terminal; one line per
    result when stderr is a file or a pipe), or progress(done, total, result) after each result.
    ship_models: send the model files with the tasks (default: with a client).
    retries: how often dask reruns a task whose worker failed (the scheduler's own
    distributed.scheduler.allowed-failures also applies to workers that die).
    """
    fmt = image_format.lstrip(".").lower()
    if fmt not in FORMATS:
        raise ValueError(f"image_format must be one of {', '.join(FORMATS)}, not '{image_format}'")
    names = [j.name for j in jobs]
    if len(set(names)) != len(names):
        raise ValueError("job names must be unique (they name the image files)")
    bar = _Bar(len(jobs)) if progress is True else None
    report: Optional[ProgressFn] = bar if bar is not None else (progress or None)
    folder = os.fspath(out_dir) if out_dir is not None else None
    if folder:
        os.makedirs(folder, exist_ok=True)
    t0 = time.perf_counter()
    results: dict[str, Result] = {}

    def finish(r: Result) -> None:
        if r.ok and folder and r.data is not None:
            r.file = os.path.join(folder, f"{r.name}.{fmt}")
            write_file(r.file, r.data)
        r.data = None
        results[r.name] = r
        if report:
            report(len(results), len(jobs), r)

    try:
        _run_all(jobs, finish, client, fmt, arrays, device, ship_models, retries)
    finally:
        if bar is not None:
            bar.close()
    ordered = [results[n] for n in names]
    if folder:
        write_index(ordered, os.path.join(folder, "index.json"), time.perf_counter() - t0)
    return ordered


def _run_all(jobs: Sequence[Job], finish: Callable[[Result], None], client: Any, fmt: str, arrays: bool,
             device: Optional[str], ship_models: Optional[bool], retries: int) -> None:
    """Renders the jobs here in order (no client) or as tasks on the client's workers, handing
    each result to finish() as it comes."""
    if client is None:
        for j in jobs:
            finish(render_job(j, fmt, arrays, device))
    else:
        from distributed import as_completed

        ship = True if ship_models is None else ship_models
        send = [j.with_models() if ship else j for j in jobs]
        futures = {}
        for j in send:
            f = client.submit(render_job, j, fmt, arrays, device, pure=False, retries=retries,
                              key=f"plumbago-render-{j.name}-{os.urandom(4).hex()}")
            futures[f] = j.name
        for f in as_completed(list(futures)):
            name = futures[f]
            try:
                r = f.result()
            except Exception as e:  # the task never returned: its worker died, it was cancelled
                err = _error(e)
                if type(e).__name__ == "KilledWorker":
                    err["message"] = f"the worker running it died ({err['message']})"
                r = Result(name, False, error=err)
            finish(r)
            f.release()


def write_index(results: Sequence[Result], path: PathLike, seconds: float = 0.0) -> None:
    """Writes index.json: the counts, the wall time and one entry per result."""
    ok = sum(r.ok for r in results)
    index = {"plumbago": _core.version(), "jobs": len(results), "ok": ok, "failed": len(results) - ok,
             "seconds": round(seconds, 3), "results": [r.entry() for r in results]}
    write_file(path, json.dumps(index, indent=1) + "\n")


# ---- command line ----------------------------------------------------------------------------

def _thread_env(threads: int) -> dict[str, str]:
    """The environment that holds a PoCL CPU device to `threads` threads (PoCL 3's pthread
    driver reads POCL_MAX_PTHREAD_COUNT, later versions POCL_CPU_MAX_CU_COUNT)."""
    return {"POCL_MAX_PTHREAD_COUNT": str(threads), "POCL_CPU_MAX_CU_COUNT": str(threads)}


def local_cluster(workers: int, threads_per_worker: int = 1, device_threads: Optional[int] = None,
                  **kwargs: Any) -> tuple[Any, Any]:
    """A dask LocalCluster of `workers` processes; device_threads holds each worker's PoCL device
    to that many threads. Returns (cluster, client)."""
    from distributed import Client, LocalCluster

    env = _thread_env(device_threads) if device_threads else {}
    cluster = LocalCluster(n_workers=workers, threads_per_worker=threads_per_worker, processes=True,
                           env=env, **kwargs)
    return cluster, Client(cluster)


def cli(argv: Optional[Sequence[str]] = None) -> int:
    """python -m plumbago.batch: renders scenes, models or a turntable into a folder with an
    index.json; exit status 0 when every render succeeded, 1 when some failed, 2 for bad usage."""
    import argparse

    ap = argparse.ArgumentParser(prog="python -m plumbago.batch", description=(
        "Render many scenes, OBJ models or turntable views of one, here or on a Dask cluster, "
        "into image files and an index.json."))
    arg = ap.add_argument
    arg("scenes", nargs="+", metavar="SCENE", help="scene .json or model .obj files")
    arg("-o", "--out", required=True, help="output folder (images and index.json)")
    arg("--turntable", type=int, metavar="N",
        help="N views of the one SCENE, the camera's azimuth swept through 360 degrees")
    arg("--start", type=float, default=0.0, metavar="DEG", help="azimuth of the first turntable view (default 0)")
    arg("--size", type=int, default=0, help="longest side of the output in pixels (default: the scene's, else the paper's cells)")
    arg("--paper-mm", type=float, default=0.0, help="longest side of the paper in mm (default: the scene's, else 210)")
    arg("--dpi", type=float, default=0.0, help="the paper's cells (grains) per inch (default: the scene's, else 127)")
    arg("--seed", type=int, default=-1, help="seed of every render (default: the scene's)")
    arg("--format", default="png", choices=FORMATS, help="image format (default png)")
    arg("--device", help="device config on the workers (default: $PLUMBAGO_DEVICE, else auto)")
    where = ap.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler, e.g. tcp://host:8786")
    where.add_argument("--scheduler-file", metavar="PATH", help="a Dask scheduler file (dask-jobqueue, dask-mpi)")
    where.add_argument("--workers", type=int, metavar="N", help="start a local Dask cluster of N worker processes")
    arg("--threads-per-worker", type=int, default=1, metavar="T", help="renders at once per local worker (default 1)")
    arg("--device-threads", type=int, metavar="K", help="hold each local worker's PoCL device to K threads")
    arg("--no-progress", action="store_true", help="no progress bar")
    args = ap.parse_args(argv)
    if args.turntable is not None and len(args.scenes) != 1:
        ap.error("--turntable takes exactly one SCENE")
    try:
        if args.turntable is not None:
            jobs = turntable_jobs(args.scenes[0], args.turntable, args.start, args.size, args.dpi, args.seed,
                                  args.paper_mm)
        else:
            jobs = scene_jobs(args.scenes, args.size, args.dpi, args.seed, args.paper_mm)
    except ValueError as e:
        ap.error(str(e))
    cluster = client = None
    try:
        if args.scheduler or args.scheduler_file or args.workers:
            try:
                from distributed import Client
            except ImportError:
                ap.error("a Dask cluster needs the dask extra: pip install 'plumbago[dask]'")
            if args.workers:
                if args.device_threads:
                    os.environ.update(_thread_env(args.device_threads))
                cluster, client = local_cluster(args.workers, args.threads_per_worker, args.device_threads)
            else:
                client = Client(args.scheduler) if args.scheduler else Client(scheduler_file=args.scheduler_file)
        elif args.device_threads:
            os.environ.update(_thread_env(args.device_threads))  # before this process opens its device
        t0 = time.perf_counter()
        results = run(jobs, args.out, client=client, device=args.device, image_format=args.format,
                      progress=not args.no_progress)
        wall = time.perf_counter() - t0
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    failed = [r for r in results if not r.ok]
    for r in failed:
        print(f"{r.name}: {r.error['type']}: {r.error['message']}", file=sys.stderr)
    print(f"{len(results)} renders, {len(results) - len(failed)} ok, {len(failed)} failed in {wall:.2f} s; "
          f"index: {os.path.join(args.out, 'index.json')}")
    return 1 if failed else 0
