"""The web page in headless Chromium: sign in, drag-and-drop uploads, live job list,
the job page (pictures, 3-D deviation view, downloads), cancel and restart.

WebGL runs on SwiftShader (no GPU); a rendered view is checked by the pixels of a
screenshot of its canvas (not blank, and coloured by deviation: red and blue)."""

from __future__ import annotations

import base64
import io
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from hullscan.client import Client, ResumeStore
from tests.e2e.embedded import EmbeddedService, implemented_stages

pytestmark = pytest.mark.browser

TIMEOUT_MS = 120_000


def sign_in(page: Any, url: str, key: str) -> None:
    page.goto(url + "/")
    page.fill("#key", key)
    page.click("#signin button[type=submit]")
    page.wait_for_selector("#drop")


def drop_files(page: Any, paths: list[Path]) -> None:
    """Drop files on the drop zone (a real DataTransfer with File objects)."""
    files = [{"name": p.name, "b64": base64.b64encode(p.read_bytes()).decode()} for p in paths]
    page.evaluate("""(files) => {
        const dt = new DataTransfer();
        for (const f of files) {
            const bin = Uint8Array.from(atob(f.b64), (c) => c.charCodeAt(0));
            dt.items.add(new File([bin], f.name, {type: "application/octet-stream"}));
        }
        const zone = document.getElementById("drop");
        zone.dispatchEvent(new DragEvent("dragover", {dataTransfer: dt, bubbles: true, cancelable: true}));
        zone.dispatchEvent(new DragEvent("drop", {dataTransfer: dt, bubbles: true, cancelable: true}));
    }""", files)


def canvas_pixels(page: Any) -> np.ndarray:
    from PIL import Image

    png = page.locator("#viewer canvas").screenshot()
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=float)


def assert_rendered_and_coloured(page: Any, both_signs: bool = True) -> None:
    """The canvas is not blank and shows the deviation colours (red and blue where the
    data has both signs in view; for a real job, at least one of them)."""
    page.wait_for_selector("#viewer[data-state=ready]", timeout=TIMEOUT_MS)
    px = canvas_pixels(page)
    assert px.std() > 10.0, "the 3-D view is blank"
    r, g, b = px[..., 0], px[..., 1], px[..., 2]
    red = np.mean((r > b + 40) & (r > g + 20))
    blue = np.mean((b > r + 40) & (b > g + 5))
    if both_signs:
        assert red > 0.005 and blue > 0.005, (red, blue)
    else:
        assert red + blue > 0.01, (red, blue)
    n = int(page.get_attribute("#viewer", "data-vertices"))
    assert int(page.get_attribute("#viewer", "data-coloured")) >= 0.9 * n


# ----------------------------------------------------------------------- fixtures' data

def sphere_mesh(radius: float = 100.0, n_u: int = 64, n_v: int = 32) -> tuple[np.ndarray, np.ndarray]:
    u = np.linspace(0, 2 * np.pi, n_u, endpoint=False)
    v = np.linspace(0.05, np.pi - 0.05, n_v)
    uu, vv = np.meshgrid(u, v)
    verts = radius * np.stack([np.sin(vv) * np.cos(uu), np.sin(vv) * np.sin(uu), np.cos(vv)],
                              -1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(n_v - 1), np.arange(n_u), indexing="ij")
    a = i * n_u + j
    b = i * n_u + (j + 1) % n_u
    c, d = a + n_u, b + n_u
    tris = np.concatenate([np.stack([a, c, b], -1).reshape(-1, 3),
                           np.stack([b, c, d], -1).reshape(-1, 3)])
    return verts, tris.astype(np.int64)


def step_box(path: Path) -> None:
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
    from OCP.IFSelect import IFSelect_RetDone
    from OCP.STEPControl import STEPControl_AsIs, STEPControl_Writer

    w = STEPControl_Writer()
    w.Transfer(BRepPrimAPI_MakeBox(10.0, 20.0, 30.0).Shape(), STEPControl_AsIs)
    assert w.Write(str(path)) == IFSelect_RetDone


@pytest.fixture(scope="module")
def results(tmp_path_factory: pytest.TempPathFactory) -> dict[str, bytes]:
    """Result files as the pipeline writes them: a mesh, per-point deviations (a
    smooth field, red on one side and blue on the other as seen by the default camera),
    the deviation picture, a STEP, a report."""
    from recon_core.deviation.pictures import render_deviation_picture
    from recon_core.deviation.ply import write_deviation_ply
    from recon_core.deviation.stats import deviation_stats
    from recon_core.export import write_mesh_ply
    from recon_core.types import Mesh

    d = tmp_path_factory.mktemp("results")
    v, t = sphere_mesh()
    write_mesh_ply(d / "mesh.ply", Mesh(v, t, None))
    rng = np.random.default_rng(0)
    p = rng.normal(size=(20_000, 3))
    p = 100.0 * p / np.linalg.norm(p, axis=1, keepdims=True)
    dev = 0.8 * (p[:, 0] + p[:, 1]) / (100.0 * np.sqrt(2.0))  # + on one side, - on the other
    write_deviation_ply(d / "deviation.ply", p, dev)
    render_deviation_picture(d / "deviation.png", p, dev, width_px=500, height_px=400)
    step_box(d / "surface.step")
    st = deviation_stats(dev, tolerance_mm=0.5)
    (d / "report.json").write_text(json.dumps({"report_version": 1, "deviation": {
        "stats": st.to_dict()}, "warnings": ["a test warning"]}))
    return {n: (d / n).read_bytes() for n in ("mesh.ply", "deviation.ply", "deviation.png",
                                              "surface.step", "report.json")}


MEDIA = {"mesh.ply": "application/ply", "deviation.ply": "application/ply",
         "deviation.png": "image/png", "surface.step": "model/step",
         "report.json": "application/json"}


def small_scans(tmp: Path, n_views: int = 5, points: int = 5_000) -> list[Path]:
    from hullscan.samples import simulate_sample

    paths = [p for p in simulate_sample("propeller", tmp, n_views=max(n_views, 2),
                                        points_per_view=points, seed=4) if p.suffix == ".ply"]
    return paths[:n_views]


# ----------------------------------------------------------------------- tests

def test_page_is_self_hosted(page: Any, api_only: Any) -> None:
    """The page and its assets come from the API; nothing from another host."""
    seen: list[str] = []
    page.on("request", lambda r: seen.append(r.url))
    page.goto(api_only.url + "/")
    page.wait_for_selector("#key")
    assert seen and all(u.startswith(api_only.url) for u in seen), seen
    assert any("/static/app.js?v=" in u for u in seen) and any("/static/app.css" in u for u in seen)
    assert page.errors == []


def test_sign_in(page: Any, api_only: Any) -> None:
    page.goto(api_only.url + "/")
    page.fill("#key", "hs_000000000000_wrong")
    page.click("#signin button[type=submit]")
    page.wait_for_selector("#signin-message:has-text('not valid')")
    page.fill("#key", api_only.key)
    page.click("#signin button[type=submit]")
    page.wait_for_selector("#who:has-text('tenant acme')")
    page.reload()  # the key is remembered in this browser
    page.wait_for_selector("#drop")
    page.click("#signout")
    page.wait_for_selector("#key")
    assert page.errors == []


def test_cancel_and_restart(page: Any, api_only: Any, tmp_path: Path) -> None:
    scan = small_scans(tmp_path, 1, 2_000)
    with Client(api_only.url, api_only.key, resume_store=ResumeStore(tmp_path / "r.json")) as c:
        job = c.submit(scan, {"until": "ingest"})  # no worker here: it stays queued
    sign_in(page, api_only.url, api_only.key)
    page.goto(f"{api_only.url}/#/jobs/{job.id}")
    page.wait_for_selector("#app[data-status=queued]")
    page.click("#cancel")
    page.wait_for_selector("#app[data-status=cancelled]")
    page.select_option("#from-stage", "ingest")
    page.click("#restart")
    page.wait_for_selector("#app[data-status=queued][data-run='2']")
    with Client(api_only.url, api_only.key, resume_store=ResumeStore(tmp_path / "r.json")) as c:
        j = c.job(job.id)
    assert j.status == "queued" and j.run == 2
    assert page.errors == []


def test_job_page_results(page: Any, svc: EmbeddedService, results: dict[str, bytes],
                          tmp_path: Path) -> None:
    """Pictures, numbers, the 3-D view and downloads of a finished job."""
    with Client(svc.url, svc.key, resume_store=ResumeStore(tmp_path / "r.json")) as c:
        job = c.wait(c.submit(small_scans(tmp_path, 1, 2_000), {"until": "ingest"}).id,
                     timeout=120)
    assert job.status == "succeeded"
    for name, data in results.items():
        svc.add_artifact(job.id, name, data, MEDIA[name])
    sign_in(page, svc.url, svc.key)
    page.goto(f"{svc.url}/#/jobs/{job.id}")
    page.wait_for_selector("#app[data-status=succeeded]")
    page.wait_for_function("() => { const i = document.querySelector("
                           "'#pictures img[data-name=\"deviation.png\"]');"
                           " return i && i.complete && i.naturalWidth > 0; }", timeout=TIMEOUT_MS)
    w = page.evaluate("document.querySelector('#pictures img').naturalWidth")
    from PIL import Image

    assert w == Image.open(io.BytesIO(results["deviation.png"])).width
    page.wait_for_selector("#verdict")
    share = json.loads(results["report.json"])["deviation"]["stats"]["within_tolerance"]
    assert 0.55 < share < 0.7  # deviations uniform in ±0.8 mm, tolerance 0.5 mm
    assert page.inner_text("#verdict").startswith(f"FAIL: {100 * share:.1f} % of 20000 points "
                                                  "within ±0.5 mm")
    assert_rendered_and_coloured(page)
    assert int(page.get_attribute("#viewer", "data-vertices")) == 64 * 32
    with page.expect_download() as dl:
        page.click("button.dl[data-name='surface.step']")
    out = tmp_path / "got.step"
    dl.value.save_as(out)
    assert out.read_bytes() == results["surface.step"]
    from tests.service.test_e2e import check_step_opens

    assert check_step_opens(out.read_bytes(), tmp_path) == 6
    assert page.errors == []


@pytest.mark.slow
def test_upload_through_the_page(page: Any, svc: EmbeddedService, tmp_path: Path) -> None:
    """Drop simulated scans on the page, start the job, watch it finish live; with the
    whole pipeline: the deviation picture, the 3-D view and the STEP download."""
    stages = implemented_stages()
    scans = small_scans(tmp_path)
    sign_in(page, svc.url, svc.key)
    drop_files(page, scans)
    page.wait_for_function(f"() => document.querySelectorAll('#files li[data-state=uploaded]')"
                           f".length === {len(scans)}", timeout=TIMEOUT_MS)
    page.select_option("#kind", "propeller")
    page.fill("#params", json.dumps({"until": stages[-1]}))
    page.click("#submit")
    page.wait_for_selector("#message:has-text('queued')")
    job_id = page.inner_text("#message").split()[1]
    row = f"#jobs tr[data-job-id='{job_id}']"
    page.wait_for_selector(f"{row}[data-status=succeeded]", timeout=900_000)
    page.click(f"{row} a")
    page.wait_for_selector("#app[data-status=succeeded]")
    with Client(svc.url, svc.key, resume_store=ResumeStore(tmp_path / "r.json")) as c:
        j = c.job(job_id)
    assert [i for i in j.params["object"].values()] == ["propeller"]
    assert [s.name for s in j.stages if s.status == "succeeded"] == stages
    if "report" not in stages:
        pytest.xfail(f"pipeline stages after {stages[-1]!r} are not implemented yet: no "
                     "deviation picture, mesh or STEP to show")
    page.wait_for_function("() => { const i = document.querySelector("
                           "'#pictures img[data-name=\"deviation.png\"]');"
                           " return i && i.complete && i.naturalWidth > 0; }", timeout=TIMEOUT_MS)
    assert_rendered_and_coloured(page, both_signs=False)
    with page.expect_download() as dl:
        page.click("button.dl[data-name='surface.step']")
    out = tmp_path / "job.step"
    dl.value.save_as(out)
    from tests.service.test_e2e import check_step_opens

    assert check_step_opens(out.read_bytes(), tmp_path) > 0
    assert page.errors == []


def test_upload_resumes_after_reload(page: Any, api_only: Any, tmp_path: Path) -> None:
    """A page closed in the middle of an upload: choosing the same file again continues
    from the bytes the service has, with the same upload id."""
    n = 850_000  # 20.4 MB of binary PLY: three chunks of 8 MiB
    pts = np.random.default_rng(9).normal(scale=500.0, size=(n, 3))
    f = tmp_path / "big_station.ply"
    f.write_bytes((f"ply\nformat binary_little_endian 1.0\nelement vertex {n}\n"
                   "property double x\nproperty double y\nproperty double z\nend_header\n"
                   ).encode() + pts.astype("<f8").tobytes())
    size = f.stat().st_size
    puts: list[str] = []
    blocked: list[str] = []

    def on_put(route: Any) -> None:
        if route.request.method == "PUT" and puts:
            blocked.append(route.request.headers.get("content-range", ""))
            route.abort("connectionreset")  # the connection goes: the page is closing
            return
        if route.request.method == "PUT":
            puts.append(route.request.headers["content-range"])
        route.continue_()

    sign_in(page, api_only.url, api_only.key)
    page.route("**/v1/uploads/*", on_put)
    page.set_input_files("#picker", str(f))
    t0 = 0
    while not blocked and t0 < 600:
        page.wait_for_timeout(100)
        t0 += 1
    assert puts == [f"bytes 0-{(8 << 20) - 1}/{size}"] and blocked
    page.unroute("**/v1/uploads/*")
    page.reload()
    page.wait_for_selector("#drop")
    after: list[str] = []
    page.on("request", lambda r: after.append(r.headers.get("content-range", ""))
            if r.method == "PUT" else None)
    page.set_input_files("#picker", str(f))
    page.wait_for_selector("#files li[data-state=uploaded]", timeout=TIMEOUT_MS)
    assert after[0] == f"bytes {8 << 20}-{(16 << 20) - 1}/{size}", after
    assert len(after) == 2
    ids = page.evaluate("Object.keys(localStorage).filter(k => k.startsWith('hullscan-upload:'))"
                        ".map(k => localStorage.getItem(k))")
    assert len(ids) == 1
    with Client(api_only.url, api_only.key, resume_store=ResumeStore(tmp_path / "r.json")) as c:
        up = c.get_upload(ids[0])
    import hashlib

    assert up.status == "complete" and up.received == size
    assert up.sha256 == hashlib.sha256(f.read_bytes()).hexdigest()
    assert page.errors == []
