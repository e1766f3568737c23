// The home view: drop scans (chunked, resumable uploads), start a job, and the job
// list with live status (the event stream of the active jobs, polling for the rest).
import { TERMINAL } from "./api.js";
import { uploadFile } from "./upload.js";
import { bytes, h, uuid } from "./util.js";

const MAX_STREAMS = 3; // browsers allow ~6 connections per host; keep some for requests

export function jobsView(api, root) {
  const files = [];
  const fileList = h("ul", { id: "files", class: "files" });
  const picker = h("input", { type: "file", multiple: true, id: "picker", hidden: true });
  const drop = h("div", { id: "drop", class: "drop", tabindex: "0" },
    h("b", {}, "Drop scan files here"), " or click to choose (PLY, PCD, XYZ, LAS/LAZ, E57)");
  const kind = h("select", { id: "kind" }, ["auto", "propeller", "hull", "generic"].map(
    (k) => h("option", { value: k }, k)));
  const tol = h("input", { id: "tolerance", type: "number", step: "0.1", min: "0.01", value: "1.0" });
  const adv = h("textarea", { id: "params", rows: "2", placeholder: '{"until": "report"}' });
  const submit = h("button", { id: "submit", disabled: true }, "Start job");
  const msg = h("div", { id: "message", class: "message" });
  const tbody = h("tbody", { id: "jobs" });
  root.replaceChildren(
    h("section", { class: "card" }, h("h2", {}, "New job"), drop, picker, fileList,
      h("div", { class: "row" }, h("label", {}, "Object ", kind),
        h("label", {}, "Tolerance (mm) ", tol), h("label", { class: "grow" }, "Parameters (JSON) ", adv),
        submit), msg),
    h("section", { class: "card" }, h("h2", {}, "Jobs"),
      h("table", { class: "jobs" }, h("thead", {}, h("tr", {}, ["job", "created", "status", "stage",
        "progress"].map((x) => h("th", {}, x)))), tbody)));

  const ready = () => files.length > 0 && files.every((f) => f.upload);
  const refreshButton = () => { submit.disabled = !ready() || files.some((f) => f.busy); };

  async function addFiles(list) {
    for (const file of list) {
      const bar = h("progress", { max: "1", value: "0" });
      const state = h("span", { class: "state" }, "waiting");
      const li = h("li", { dataset: { name: file.name } }, h("span", { class: "fname" }, file.name),
        h("span", { class: "fsize" }, bytes(file.size)), bar, state);
      fileList.append(li);
      const item = { file, busy: true, li, upload: null, forget: null };
      files.push(item);
      refreshButton();
      try {
        const res = await uploadFile(api, file, (phase, d, t) => {
          bar.value = t ? d / t : 1;
          state.textContent = phase === "done" ? "uploaded" : `${phase} ${Math.round(100 * (t ? d / t : 1))} %`;
        });
        item.upload = res.upload;
        item.forget = res.forget;
        li.dataset.state = "uploaded";
      } catch (e) {
        state.textContent = `failed: ${e.message}`;
        li.dataset.state = "failed";
        li.classList.add("bad");
      }
      item.busy = false;
      refreshButton();
    }
  }

  drop.addEventListener("click", () => picker.click());
  picker.addEventListener("change", () => addFiles([...picker.files]));
  drop.addEventListener("dragover", (e) => { e.preventDefault(); drop.classList.add("over"); });
  drop.addEventListener("dragleave", () => drop.classList.remove("over"));
  drop.addEventListener("drop", (e) => {
    e.preventDefault();
    drop.classList.remove("over");
    addFiles([...e.dataTransfer.files]);
  });

  let idem = uuid(); // one key per job to be: a retried click is the same job
  submit.addEventListener("click", async () => {
    let params = {};
    try {
      params = adv.value.trim() ? JSON.parse(adv.value) : {};
    } catch (e) {
      msg.textContent = `parameters: ${e.message}`;
      return;
    }
    params.object = { ...(params.object || {}), kind: kind.value };
    params.deviation = { ...(params.deviation || {}), tolerance_mm: Number(tol.value) };
    submit.disabled = true;
    try {
      const job = await api.createJob(files.map((f) => f.upload.id), params, idem);
      files.forEach((f) => f.forget && f.forget());
      files.length = 0;
      fileList.replaceChildren();
      idem = uuid();
      msg.textContent = `job ${job.id} queued`;
      await list.refresh();
    } catch (e) {
      msg.textContent = e.message;
      refreshButton();
    }
  });

  const list = jobList(api, tbody);
  list.refresh();
  return () => list.stop();
}

function jobList(api, tbody) {
  const streams = new Map();
  let timer = null;
  let stopped = false;

  function row(job) {
    let tr = tbody.querySelector(`tr[data-job-id="${job.id}"]`);
    if (!tr) {
      tr = h("tr", { dataset: { jobId: job.id } },
        h("td", {}, h("a", { href: `#/jobs/${job.id}` }, job.id.slice(0, 12))),
        h("td", {}, new Date(job.created_at).toLocaleString()), h("td", { class: "status" }),
        h("td", { class: "stage" }), h("td", {}, h("progress", { max: "1", value: "0" })));
      tbody.append(tr);
    }
    update(tr, job.status, job.current_stage, job.progress);
    return tr;
  }

  function update(tr, status, stage, progress) {
    if (status) {
      tr.dataset.status = status;
      tr.querySelector(".status").textContent = status;
      tr.querySelector(".status").className = `status s-${status}`;
    }
    if (stage !== undefined) tr.querySelector(".stage").textContent = stage || "";
    if (typeof progress === "number") tr.querySelector("progress").value = progress;
  }

  function follow(job) {
    if (streams.has(job.id) || streams.size >= MAX_STREAMS || TERMINAL.has(job.status)) return;
    const ctl = new AbortController();
    streams.set(job.id, ctl);
    const tr = row(job);
    api.events(job.id, (ev, d) => {
      if (ev === "job" || ev === "end") update(tr, d.status, d.current_stage, d.progress);
      else if (ev === "status") update(tr, d.status);
      else if (ev === "progress") update(tr, undefined, d.stage, d.progress);
      else if (ev === "stage") update(tr, undefined, d.stage);
    }, ctl.signal).catch(() => {}).finally(() => { streams.delete(job.id); });
  }

  async function refresh() {
    if (stopped) return;
    try {
      const { items } = await api.jobs();
      const order = items.map((j) => row(j));
      tbody.replaceChildren(...order);
      items.forEach(follow);
    } catch (_) { /* next round */ }
    clearTimeout(timer);
    timer = setTimeout(refresh, 4000);
  }

  return {
    refresh,
    stop() {
      stopped = true;
      clearTimeout(timer);
      streams.forEach((c) => c.abort());
    },
  };
}
