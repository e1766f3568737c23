// A job's page: live status and stages (event stream), cancel / restart, the report's
// numbers and pictures, the 3-D deviation view, and downloads of every artifact.
import { TERMINAL } from "./api.js";
import { bytes, fmt, h, table } from "./util.js";

const STAGES = ["ingest", "register", "filter", "mesh", "fit", "deviation", "export", "report"];

export function jobView(api, root, id) {
  const ctl = new AbortController();
  const status = h("span", { id: "status", class: "badge" }, "…");
  const bar = h("progress", { id: "progress", max: "1", value: "0" });
  const cancel = h("button", { id: "cancel" }, "Cancel");
  const fromStage = h("select", { id: "from-stage" }, h("option", { value: "" }, "first unfinished"),
    STAGES.map((s) => h("option", { value: s }, s)));
  const restart = h("button", { id: "restart" }, "Restart");
  const stages = h("div", { id: "stages" });
  const error = h("div", { id: "error", class: "message bad" });
  const numbers = h("div", { id: "numbers" });
  const pictures = h("div", { id: "pictures", class: "pictures" });
  const viewer = h("div", { id: "viewer", class: "viewer" });
  const downloads = h("ul", { id: "downloads", class: "downloads" });
  root.replaceChildren(
    h("p", {}, h("a", { href: "#/" }, "← all jobs")),
    h("section", { class: "card" }, h("h2", {}, `Job ${id}`),
      h("div", { class: "row" }, status, bar, cancel, h("label", {}, "from ", fromStage), restart),
      error, stages),
    h("section", { class: "card" }, h("h2", {}, "Results"), numbers, pictures),
    h("section", { class: "card" }, h("h2", {}, "3-D deviation view"), viewer),
    h("section", { class: "card" }, h("h2", {}, "Downloads"), downloads));

  let job = null;
  let loaded = null; // run whose results are shown
  const urls = [];

  function render(j) {
    job = j;
    status.textContent = j.status;
    status.className = `badge s-${j.status}`;
    root.dataset.status = j.status;
    root.dataset.run = String(j.run);
    bar.value = j.progress;
    cancel.disabled = TERMINAL.has(j.status);
    restart.disabled = !(j.status === "failed" || j.status === "cancelled" || j.status === "succeeded");
    error.textContent = j.error ? `${j.error.code}: ${j.error.message}` : "";
    stages.replaceChildren(table(["stage", "status", "progress", "s", "message"], j.stages.map((s) => [
      s.name, s.status, h("progress", { max: "1", value: String(s.progress) }),
      s.seconds === null ? "" : s.seconds.toFixed(1), s.message || ""])));
    downloads.replaceChildren(...j.artifacts.map((a) => h("li", {},
      h("button", { class: "dl", dataset: { name: a.name }, onclick: () => download(a) }, a.name),
      h("span", { class: "fsize" }, ` ${bytes(a.size)}`))));
    if (TERMINAL.has(j.status) && loaded !== `${j.run}:${j.artifacts.length}`) {
      loaded = `${j.run}:${j.artifacts.length}`;
      results(j);
    }
  }

  async function download(a) {
    const blob = await api.blob(a.url);
    const url = URL.createObjectURL(blob);
    const link = h("a", { href: url, download: a.name.split("/").pop() });
    document.body.append(link);
    link.click();
    link.remove();
    setTimeout(() => URL.revokeObjectURL(url), 60000);
  }

  async function results(j) {
    const names = new Set(j.artifacts.map((a) => a.name));
    const pngs = j.artifacts.filter((a) => a.name.endsWith(".png"));
    pngs.sort((a, b) => (b.name === "deviation.png") - (a.name === "deviation.png"));
    pictures.replaceChildren(...pngs.map((a) => {
      const img = h("img", { alt: a.name, dataset: { name: a.name } });
      api.blob(a.url).then((b) => {
        const u = URL.createObjectURL(b);
        urls.push(u);
        img.src = u;
      }).catch(() => { img.alt = `${a.name}: not loaded`; });
      return h("figure", {}, img, h("figcaption", {}, a.name));
    }));
    let report = null;
    if (names.has("report.json")) {
      try { report = await api.report(j.id); } catch (_) { report = null; }
    }
    numbers.replaceChildren(...reportNumbers(report));
    const meshA = j.artifacts.find((a) => a.name === "mesh.ply");
    const devA = j.artifacts.find((a) => a.name === "deviation.ply");
    if (!meshA && !devA) {
      viewer.replaceChildren(h("p", { class: "muted" }, "no mesh or deviation cloud in this job"));
      viewer.dataset.state = "empty";
      return;
    }
    viewer.replaceChildren(h("p", { class: "muted" }, "loading the mesh …"));
    try {
      const [mesh, dev, viewerMod] = await Promise.all([
        meshA ? api.arrayBuffer(meshA.url) : null, devA ? api.arrayBuffer(devA.url) : null,
        import("./viewer.js")]);
      const st = report && report.deviation && (report.deviation.stats || report.deviation);
      const pc = st && st.percentiles_mm;
      const range = pc ? Math.max(Math.abs(pc.p1), Math.abs(pc.p99)) || null : null;
      const v = viewerMod.showDeviation(viewer, { mesh, deviation: dev, range });
      viewer.append(h("div", { class: "legend" }, h("span", {}, `−${fmt(v.range)} mm`),
        h("span", { class: "ramp" }), h("span", {}, `+${fmt(v.range)} mm`)));
    } catch (e) {
      viewer.replaceChildren(h("p", { class: "bad" }, `3-D view: ${e.message}`));
      viewer.dataset.state = "error";
    }
  }

  cancel.addEventListener("click", async () => {
    try { render(await api.cancel(id)); } catch (e) { error.textContent = e.message; }
  });
  restart.addEventListener("click", async () => {
    try {
      render(await api.restart(id, fromStage.value ? { from_stage: fromStage.value } : {}));
      follow();
    } catch (e) { error.textContent = e.message; }
  });

  let pending = null;
  const refetch = () => {
    if (pending) return;
    pending = setTimeout(async () => {
      pending = null;
      try { render(await api.job(id)); } catch (_) { /* next event */ }
    }, 250);
  };

  async function follow() {
    while (!ctl.signal.aborted) {
      try {
        const last = await api.events(id, (ev, d) => {
          if (ev === "job" || ev === "end") render(d);
          else if (ev === "progress") { bar.value = d.progress; refetch(); } else refetch();
        }, ctl.signal);
        if (last === "end" || last === "deleted") return;
      } catch (e) {
        if (ctl.signal.aborted) return;
        if (e.status === 404) { error.textContent = e.message; return; }
        await new Promise((r) => setTimeout(r, 2000));
      }
    }
  }

  api.job(id).then((j) => { render(j); follow(); }).catch((e) => { error.textContent = e.message; });
  return () => { ctl.abort(); urls.forEach((u) => URL.revokeObjectURL(u)); };
}

function reportNumbers(report) {
  if (!report) return [h("p", { class: "muted" }, "no report (yet)")];
  const out = [];
  const dev = report.deviation || {};
  const st = dev.stats || dev;
  if (st && st.within_tolerance !== undefined && st.within_tolerance !== null) {
    const v = report.verdict || {};
    const need = v.required_share
      || (report.parameters && report.parameters.deviation && report.parameters.deviation.required_share)
      || 0.95;
    const pass = "pass" in v ? v.pass : st.within_tolerance >= need;
    out.push(h("div", { id: "verdict", class: `verdict ${pass ? "pass" : "fail"}` },
      `${pass ? "PASS" : "FAIL"}: ${(100 * st.within_tolerance).toFixed(1)} % of ${st.count} points within ±${st.tolerance_mm} mm (required ${(100 * need).toFixed(0)} %)`));
    const pc = st.percentiles_mm || {};
    out.push(table(["min", "max", "mean", "std", "rms", "p5", "p95"],
      [[st.min_mm, st.max_mm, st.mean_mm, st.std_mm, st.rms_mm, pc.p5, pc.p95]]));
  }
  const views = report.registration && report.registration.views;
  if (Array.isArray(views) && views.length) {
    out.push(h("h3", {}, "Registration"), table(["view", "fitness", "RMSE mm", "state"], views.map((v) => [
      v.name, v.fitness, v.inlier_rmse_mm, v.failed ? `failed: ${v.reason || ""}` : (v.converged === false ? "not converged" : "converged") + (v.weakly_constrained ? `; weakly constrained${typeof v.slip_mm === "number" ? ` (slip ~${v.slip_mm.toFixed(2)} mm)` : ""}` : "")])));
  }
  const prop = report.propeller;
  const secs = prop && (prop.blade_parameters || prop.sections || prop.blade);
  if (Array.isArray(secs) && secs.length) {
    const D = prop.diameter_mm || prop.D;
    out.push(h("h3", {}, `Propeller${prop.Z ? `: Z = ${prop.Z}` : ""}${D ? `, D = ${fmt(D, 1)} mm` : ""}`),
      table(["r/R", "chord mm", "pitch mm", "rake mm", "skew °", "thickness mm"], secs.map((s) => [
        s.r_over_R, s.chord_mm, s.pitch_mm, s.rake_mm, s.skew_deg, s.max_thickness_mm])));
  }
  const hull = report.hull;
  if (hull && (hull.length_mm || hull.beam_mm)) {
    out.push(h("h3", {}, "Hull"), table(["length mm", "beam mm", "depth mm", "stations", "waterlines"], [[
      hull.length_mm, hull.beam_mm, hull.depth_mm, (hull.stations_x_mm || []).length,
      (hull.waterlines_z_mm || []).length]]));
  }
  if (Array.isArray(report.surfaces) && report.surfaces.length) {
    out.push(h("h3", {}, "Surfaces"), table(["surface", "rms mm", "max mm", "within tolerance"],
      report.surfaces.map((x) => [x.name, x.rms_mm, x.max_deviation_mm ?? x.max_mm, x.within_tolerance])));
  }
  if (Array.isArray(report.warnings) && report.warnings.length) {
    out.push(h("ul", { class: "warn" }, report.warnings.map((w) => h("li", {}, w.message || String(w)))));
  }
  return out.length ? out : [h("p", { class: "muted" }, "the report has no numbers to show")];
}
