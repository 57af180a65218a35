"""plumbago.batch: many renders here or on a Dask LocalCluster of worker processes, byte for
byte the same as renders in this process; a bad scene or a dead worker fails alone."""
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import plumbago
from plumbago import batch
from conftest import require_dask

SIZE = 128  # small renders keep the test short


def jobs_with_a_bad_one(scenes):
    jobs = batch.turntable_jobs(os.path.join(scenes, "church.json"), views=6, size=SIZE, paper_mm=SIZE * 25.4 / 150)
    jobs += batch.scene_jobs([os.path.join(scenes, "cube.obj")], size=SIZE, paper_mm=SIZE / 5)
    bad = batch.Job("bad-fov", {"model": "church.obj", "camera": {"fov": 500}}, scenes, size=SIZE, paper_mm=SIZE / 5)
    return jobs[:3] + [bad] + jobs[3:]


def local_reference(job, tmp_path):
    """The job rendered in this process through the public API: (intensity, PNG bytes)."""
    img, _ = plumbago.render(job.scene, size=job.size, paper_mm=job.paper_mm, seed=job.seed, base_dir=job.base_dir)
    out = tmp_path / f"ref-{job.name}.png"
    plumbago.write_image(out, img)
    return img, out.read_bytes()


def check_index(folder, results):
    with open(os.path.join(folder, "index.json")) as f:
        index = json.load(f)
    assert index["jobs"] == len(results) and index["ok"] + index["failed"] == len(results)
    assert [e["name"] for e in index["results"]] == [r.name for r in results]
    for e, r in zip(index["results"], results):
        assert e["ok"] == r.ok
        if r.ok:
            assert os.path.exists(os.path.join(folder, e["file"])) and e["report"]["width"] > 0
        else:
            assert e["error"]["message"] and "file" not in e
    return index


def test_turntable_jobs_sweep_the_azimuth(scenes):
    jobs = batch.turntable_jobs(os.path.join(scenes, "church.json"), views=4, start=10, size=64, paper_mm=64 * 25.4 / 150)
    assert [j.scene["camera"]["azimuth"] for j in jobs] == [10, 100, 190, 280]
    assert len({j.name for j in jobs}) == 4 and all(j.scene["steps"] for j in jobs)
    with pytest.raises(ValueError):
        batch.turntable_jobs({"model": "x.obj", "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}})
    # the views differ: the camera really moved
    a = batch.render_job(jobs[0], array=True)
    b = batch.render_job(jobs[1], array=True)
    assert a.ok and b.ok and not np.array_equal(a.image, b.image)


def test_local_batch_writes_images_and_index(scenes, tmp_path):
    jobs = batch.scene_jobs([os.path.join(scenes, "cube.obj"), os.path.join(scenes, "missing.json")], size=64, paper_mm=64 / 5)
    seen = []
    results = batch.run(jobs, tmp_path / "out", progress=lambda done, total, r: seen.append((done, total)))
    assert seen == [(1, 2), (2, 2)]
    assert [r.ok for r in results] == [True, False]
    assert results[1].error["type"] == "FileNotFound" and results[1].error["code"] == 11
    check_index(tmp_path / "out", results)
    _, png = local_reference(jobs[0], tmp_path)
    assert (tmp_path / "out" / "cube.png").read_bytes() == png


@pytest.fixture(scope="module")
def cluster():
    require_dask()
    import dask
    # a task whose worker dies fails at once (the default reruns it up to 3 times), so that the
    # dead-worker test sees the per-task error entry
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
        cl, client = batch.local_cluster(2, threads_per_worker=1, dashboard_address=None)
    yield client
    client.close()
    cl.close()


def test_cluster_batch_matches_local_renders(scenes, tmp_path, cluster):
    jobs = jobs_with_a_bad_one(scenes)
    assert len(jobs) == 8
    out = tmp_path / "out"
    results = batch.run(jobs, out, client=cluster, arrays=True)
    workers = {r.worker for r in results}
    assert len(workers) == 2  # both worker processes rendered
    assert os.getpid() not in {int(w.rsplit(":", 1)[1]) for w in workers}
    bad = [r for r in results if not r.ok]
    assert [r.name for r in bad] == ["bad-fov"]
    assert bad[0].error["type"] == "OutOfRange" and "fov" in bad[0].error["message"]
    check_index(out, results)
    for job, r in zip(jobs, results):
        if job.name == "bad-fov":
            continue
        img, png = local_reference(job, tmp_path)
        assert np.array_equal(r.image, img), job.name  # bit for bit: the same seeds
        assert (out / f"{job.name}.png").read_bytes() == png, job.name


def test_a_dead_worker_fails_only_its_tasks(scenes, tmp_path, cluster):
    jobs = batch.turntable_jobs(os.path.join(scenes, "church.json"), views=8, size=192, paper_mm=192 * 25.4 / 150)
    pids = cluster.run(os.getpid)
    victim = sorted(pids)[0]
    killed = []

    def kill_once(done, total, r):
        if killed:
            return
        # once the victim holds a task, kill its process (its nanny starts a new one)
        deadline = time.time() + 60
        while not cluster.processing(workers=[victim]).get(victim) and time.time() < deadline:
            time.sleep(0.005)
        os.kill(pids[victim], signal.SIGKILL)
        killed.append(victim)

    results = batch.run(jobs, tmp_path / "out", client=cluster, progress=kill_once)
    assert killed and len(results) == len(jobs)
    dead = [r for r in results if not r.ok]
    assert 1 <= len(dead) < len(jobs)
    for r in dead:
        assert r.error["type"] == "KilledWorker" and "worker running it died" in r.error["message"]
    index = check_index(tmp_path / "out", results)
    assert index["failed"] == len(dead)
    for job, r in zip(jobs, results):  # the others' results are kept and right
        if r.ok:
            assert (tmp_path / "out" / f"{job.name}.png").read_bytes() == local_reference(job, tmp_path)[1]


def test_command_line(scenes, tmp_path):
    out = tmp_path / "cli"
    cmd = [sys.executable, "-m", "plumbago.batch", os.path.join(scenes, "church.json"), "--turntable", "2",
           "--size", "64", "--paper-mm", "10.84", "-o", str(out)]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert "2 renders, 2 ok, 0 failed" in p.stdout and "2/2" in p.stderr  # summary and bar
    assert sorted(os.listdir(out)) == ["church-az000.0.png", "church-az180.0.png", "index.json"]
    p = subprocess.run(cmd[:3] + ["--size", "64", "--paper-mm", "10.84", "-o", str(out), os.path.join(scenes, "nothing.obj")],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 1 and "nothing: FileNotFound" in p.stderr
    p = subprocess.run(cmd[:3] + ["--turntable", "2", "-o", str(out), "a.json", "b.json"],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 2 and "exactly one SCENE" in p.stderr
