"""The `hullscan` command line: keys, the HTTP client commands against a real embedded
service, ``demo``, and ``hullscan run`` writing the same artifact set as a service job."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hullscan.cli import app
from services.media import list_artifact_files

from .embedded import REPO, EmbeddedService, fast_until, implemented_stages, service_env

runner = CliRunner()


@pytest.fixture(scope="module")
def svc(tmp_path_factory: pytest.TempPathFactory) -> Iterator[EmbeddedService]:
    with EmbeddedService(tmp_path_factory.mktemp("svc")) as s:
        yield s


@pytest.fixture(scope="module")
def scans(tmp_path_factory: pytest.TempPathFactory) -> list[Path]:
    from hullscan.samples import simulate_sample

    out = tmp_path_factory.mktemp("scans")
    return [p for p in simulate_sample("propeller", out, n_views=5, points_per_view=5_000, seed=2)
            if p.suffix == ".ply"]


@pytest.fixture
def cli_env(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> dict[str, str]:
    for k in list(os.environ):
        if k.startswith("HULLSCAN_"):
            monkeypatch.delenv(k)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    return {"HULLSCAN_DATA_DIR": str(tmp_path / "data")}


def test_keys_create_list_revoke(tmp_path: Path, cli_env: dict[str, str]) -> None:
    from services.db import session_scope
    from services.keys import authenticate
    from services.settings import Settings

    r = runner.invoke(app, ["keys", "create", "acme", "--label", "ci"], env=cli_env)
    assert r.exit_code == 0, r.output
    key = r.stdout.strip().splitlines()[-1]
    assert key.startswith("hs_")
    settings = Settings(_env_file=None, data_dir=tmp_path / "data")  # type: ignore[call-arg]
    with session_scope(str(settings.database_url)) as s:
        t = authenticate(s, settings, key)
        assert t is not None and t.name == "acme"
    r = runner.invoke(app, ["keys", "list"], env=cli_env)
    key_id = key[3:].split("_", 1)[0]
    assert r.exit_code == 0 and key_id in r.stdout and "acme" in r.stdout and "active" in r.stdout
    r = runner.invoke(app, ["keys", "revoke", key_id], env=cli_env)
    assert r.exit_code == 0, r.output
    with session_scope(str(settings.database_url)) as s:
        assert authenticate(s, settings, key) is None
    r = runner.invoke(app, ["keys", "list", "--tenant", "acme"], env=cli_env)
    assert "revoked" in r.stdout
    assert runner.invoke(app, ["keys", "revoke", "ffffffffffff"], env=cli_env).exit_code == 1
    assert runner.invoke(app, ["keys", "create", " "], env=cli_env).exit_code == 2


def test_submit_status_wait_download(svc: EmbeddedService, scans: list[Path], tmp_path: Path,
                                     cli_env: dict[str, str]) -> None:
    stage = "ingest"  # the commands are under test here, not the stages
    env = {"HULLSCAN_URL": svc.url, "HULLSCAN_API_KEY": svc.key}
    r = runner.invoke(app, ["submit", *map(str, scans), "--kind", "propeller", "--until", stage],
                      env=env)
    assert r.exit_code == 0, r.output
    job_id = r.stdout.strip().splitlines()[-1]
    assert len(job_id) == 32
    r = runner.invoke(app, ["wait", job_id, "--timeout", "600"], env=env)
    assert r.exit_code == 0, (r.output, svc.tail())
    assert f"job {job_id}  succeeded" in r.stdout
    r = runner.invoke(app, ["status", job_id], env=env)
    assert r.exit_code == 0 and "ingest" in r.stdout and "succeeded" in r.stdout
    r = runner.invoke(app, ["status", job_id, "--json"], env=env)
    assert json.loads(r.stdout)["id"] == job_id
    svc.add_artifact(job_id, "surface.step", b"ISO-10303-21;\n" * 1000, "model/step")
    out = tmp_path / "dl"
    r = runner.invoke(app, ["download", job_id, "--out", str(out)], env=env)
    assert r.exit_code == 0, r.output
    assert (out / "surface.step").read_bytes() == b"ISO-10303-21;\n" * 1000
    r = runner.invoke(app, ["download", job_id, "missing.igs", "--out", str(out)], env=env)
    assert r.exit_code == 3 and "artifact_not_found" in r.output
    # bad usage and refusals: clear messages, distinct exit codes
    assert runner.invoke(app, ["status", job_id], env={"HULLSCAN_URL": svc.url,
                                                       "HULLSCAN_API_KEY": ""}).exit_code == 2
    r = runner.invoke(app, ["status", job_id], env={**env, "HULLSCAN_API_KEY": "hs_0_bad"})
    assert r.exit_code == 3 and "401" in r.output
    r = runner.invoke(app, ["submit", str(tmp_path / "nope.ply")], env=env)
    assert r.exit_code == 2 and "no such file" in r.output


@pytest.mark.slow
def test_submit_wait_out(svc: EmbeddedService, scans: list[Path], tmp_path: Path,
                         cli_env: dict[str, str]) -> None:
    env = {"HULLSCAN_URL": svc.url, "HULLSCAN_API_KEY": svc.key}
    out = tmp_path / "results"
    r = runner.invoke(app, ["submit", *map(str, scans), "--until", fast_until(),
                            "--wait", "--out", str(out)], env=env)
    assert r.exit_code == 0, r.output
    job_id = r.stdout.splitlines()[0].strip()
    assert f"job {job_id}  succeeded" in r.stdout
    from hullscan.client import Client, ResumeStore

    with Client(svc.url, svc.key, resume_store=ResumeStore(tmp_path / "r.json")) as c:
        names = sorted(a.name for a in c.job(job_id).artifacts)
    assert sorted(p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file()) == names


def test_submit_wait_fails_with_exit_1(svc: EmbeddedService, tmp_path: Path,
                                       cli_env: dict[str, str]) -> None:
    """A job that fails (one scan of one point: nothing to register) exits 1 and says why."""
    one = tmp_path / "one.ply"
    one.write_text("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                   "property float z\nend_header\n0 0 0\n")
    env = {"HULLSCAN_URL": svc.url, "HULLSCAN_API_KEY": svc.key}
    r = runner.invoke(app, ["submit", str(one), "--wait"], env=env)
    assert r.exit_code == 1, r.output
    assert "failed" in r.stdout and "error " in r.stdout


@pytest.mark.slow
def test_demo(tmp_path: Path) -> None:
    """``hullscan demo --no-keep``: service up, key, sample job through the client, summary."""
    stage = implemented_stages()[-1]
    env = service_env(tmp_path / "demo")
    p = subprocess.run([sys.executable, "-m", "hullscan.cli", "demo", "--data-dir",
                        str(tmp_path / "demo"), "--points", "4000", "--until", stage,
                        "--no-keep", "--port", "0"], env=env, cwd=str(REPO), capture_output=True,
                       text=True, timeout=600)
    assert p.returncode == 0, (p.stdout, p.stderr[-3000:])
    out = p.stdout
    assert "succeeded" in out and "web page: http://127.0.0.1:" in out
    key = out.split("API key:")[1].split()[0]
    assert key.startswith("hs_")
    if "report" in implemented_stages():
        for name in ("surface.step", "surface.igs", "report.html"):
            assert name in out
            assert str(tmp_path / "demo" / "storage" / "jobs") in out


def test_worker_command_runs_jobs(tmp_path: Path, scans: list[Path]) -> None:
    """``hullscan worker`` beside an API started on its own (the production layout)."""
    import contextlib
    import signal
    import time

    import httpx

    from hullscan.client import Client, ResumeStore
    from services.db import migrate
    from services.keys import create_key
    from services.settings import Settings

    from .embedded import free_port

    data = tmp_path / "svc"
    env = service_env(data)
    settings = Settings(_env_file=None, data_dir=data)  # type: ignore[call-arg]
    migrate(str(settings.database_url))
    port = free_port()
    logs = [open(tmp_path / n, "wb") for n in ("api.log", "worker.log")]  # noqa: SIM115
    procs = [subprocess.Popen([sys.executable, "-m", "api", "--port", str(port)], env=env,
                              cwd=str(REPO), stdout=logs[0], stderr=subprocess.STDOUT,
                              start_new_session=True),
             subprocess.Popen([sys.executable, "-m", "hullscan.cli", "worker", "--concurrency",
                               "1"], env=env, cwd=str(REPO), stdout=logs[1],
                              stderr=subprocess.STDOUT, start_new_session=True)]
    try:
        url = f"http://127.0.0.1:{port}"
        t0 = time.monotonic()
        while True:
            with contextlib.suppress(httpx.HTTPError):
                if httpx.get(url + "/healthz", timeout=2).status_code == 200:
                    break
            assert time.monotonic() - t0 < 60 and procs[0].poll() is None, \
                (tmp_path / "api.log").read_text()
            time.sleep(0.2)
        key = create_key("acme", settings=settings)
        with Client(url, key, resume_store=ResumeStore(tmp_path / "r.json")) as c:
            job = c.submit(scans[:2], {"until": "ingest"})
            job = c.wait(job.id, timeout=300)
        assert job.status == "succeeded", (tmp_path / "worker.log").read_text()[-3000:]
        assert procs[1].poll() is None  # the worker keeps serving
    finally:
        for p in procs:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(p.pid, signal.SIGTERM)
        for p in procs:
            try:
                p.wait(30)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
        for f in logs:
            f.close()


# ----------------------------------------------------------------------- hullscan run vs a job

def _local_run(scans: list[Path], out: Path, params: dict, unit: str | None) -> set[str]:
    pfile = out.parent / f"{out.name}-params.json"
    pfile.write_text(json.dumps(params))
    args = ["run", *map(str, scans), "--out", str(out), "--params", str(pfile)]
    if unit:
        args += ["--unit", unit]
    # the command as a user runs it, in its own process (pytest's warnings-as-errors stay here)
    r = subprocess.run([sys.executable, "-m", "hullscan.cli", *args], cwd=str(REPO),
                       capture_output=True, text=True, timeout=1500)
    assert r.returncode == 0, (r.stdout[-2000:], r.stderr[-3000:])
    assert "done in" in r.stdout and str(out / "report.json") in r.stdout
    return {p.relative_to(out).as_posix() for p in list_artifact_files(out)}


def _service_run(svc: EmbeddedService, scans: list[Path], params: dict,
                 unit: str | None) -> set[str]:
    from hullscan.client import Client, ResumeStore

    with Client(svc.url, svc.key, resume_store=ResumeStore(svc.data_dir / "r.json")) as c:
        job = c.wait(c.submit(scans, params, unit=unit).id, timeout=1500)
    assert job.status == "succeeded", (job.error_code, job.error_message, svc.tail())
    return {a.name for a in job.artifacts}


FULL = {"surface.step", "surface.igs", "report.json", "report.html"}
INCOMPLETE = [s for s in ("ingest", "register", "filter", "mesh", "fit", "deviation", "export",
                           "report") if s not in implemented_stages()]


@pytest.mark.slow
@pytest.mark.timeout(1800)
@pytest.mark.xfail(bool(INCOMPLETE), strict=False,
                   reason=f"pipeline stages not implemented yet: {INCOMPLETE} "
                          "(hullscan run runs every stage, so it stops at the first missing one)")
@pytest.mark.parametrize("sample", ["bunny", "hull"])
def test_run_writes_the_same_artifacts_as_a_job(sample: str, svc: EmbeddedService,
                                                tmp_path: Path, request: pytest.FixtureRequest
                                                ) -> None:
    if sample == "bunny":
        data = request.getfixturevalue("shared_data") / "stanford_bunny_scans" / "data"
        # three neighbouring real scans (45 deg apart; all ten take 67 s here, and the
        # registration of all ten is measured in test_registration_bunny)
        scans, unit = [data / f"bun{a:03d}.ply" for a in (0, 45, 315)], "m"
        # Poisson at depth 8 (default up to 10: 1.4 M triangles, 80 s): same stages and files
        params = {"object": {"kind": "generic"}, "meshing": {"depth_max": 8}}
    else:
        from hullscan.samples import simulate_sample

        scans = [p for p in simulate_sample("hull", tmp_path / "hull", n_views=5,
                                            points_per_view=6_000, seed=3) if p.suffix == ".ply"]
        unit, params = None, {"object": {"kind": "hull"}}
    import concurrent.futures

    with concurrent.futures.ThreadPoolExecutor(1) as pool:  # the job runs in the worker process
        remote_f = pool.submit(_service_run, svc, scans, params, unit)
        local = _local_run(scans, tmp_path / "local", params, unit)
        remote = remote_f.result()
    assert local == remote
    assert FULL <= local, sorted(local)
