// The hullscan HTTP API from the page: Bearer auth, JSON errors, server-sent events
// read through fetch (EventSource cannot send an Authorization header).
export class ApiError extends Error {
  constructor(status, code, message) {
    super(`${status} ${code}: ${message}`);
    this.status = status;
    this.code = code;
  }
}

export class Api {
  constructor(key, base = "") {
    this.key = key;
    this.base = base;
  }

  headers(extra = {}) {
    return { Authorization: `Bearer ${this.key}`, ...extra };
  }

  async request(method, path, { json, body, headers = {}, ok = [200], raw = false, signal } = {}) {
    const init = { method, headers: this.headers(headers), signal };
    if (json !== undefined) {
      init.body = JSON.stringify(json);
      init.headers["Content-Type"] = "application/json";
    } else if (body !== undefined) {
      init.body = body;
    }
    const r = await fetch(this.base + path, init);
    if (!ok.includes(r.status)) {
      let code = `http_${r.status}`;
      let message = r.statusText;
      try {
        const b = await r.json();
        code = b.code || code;
        message = b.message || message;
      } catch (_) { /* not JSON */ }
      throw new ApiError(r.status, code, message);
    }
    if (raw) return r;
    if (method === "HEAD" || r.status === 204) return r;
    return r.json();
  }

  tenant() { return this.request("GET", "/v1/tenant"); }
  jobs(limit = 50) { return this.request("GET", `/v1/jobs?limit=${limit}`); }
  job(id) { return this.request("GET", `/v1/jobs/${id}`); }
  cancel(id) { return this.request("POST", `/v1/jobs/${id}/cancel`, { ok: [202] }); }
  restart(id, body = {}) {
    return this.request("POST", `/v1/jobs/${id}/restart`, { json: body, ok: [202] });
  }
  report(id) { return this.request("GET", `/v1/jobs/${id}/report`); }

  createJob(uploadIds, params, idempotencyKey) {
    return this.request("POST", "/v1/jobs", {
      json: { inputs: uploadIds.map((id) => ({ upload_id: id })), params },
      headers: { "Idempotency-Key": idempotencyKey }, ok: [202],
    });
  }

  async blob(url) {
    const r = await this.request("GET", url, { raw: true });
    return r.blob();
  }

  async arrayBuffer(url) {
    const r = await this.request("GET", url, { raw: true });
    return r.arrayBuffer();
  }

  // Calls onEvent(name, data) for each event until "end"/"deleted", the stream closes,
  // or signal aborts. Resolves with the last event name.
  async events(id, onEvent, signal, waitS = 300) {
    const r = await this.request("GET", `/v1/jobs/${id}/events?wait=${waitS}`,
      { raw: true, signal });
    const reader = r.body.getReader();
    const dec = new TextDecoder();
    let buf = "";
    let name = "message";
    let data = [];
    let last = null;
    for (;;) {
      const { value, done } = await reader.read();
      if (done) return last;
      buf += dec.decode(value, { stream: true });
      let nl;
      while ((nl = buf.indexOf("\n")) >= 0) {
        const line = buf.slice(0, nl).replace(/\r$/, "");
        buf = buf.slice(nl + 1);
        if (line === "") {
          if (data.length) {
            let payload;
            try { payload = JSON.parse(data.join("\n")); } catch (_) { payload = { text: data.join("\n") }; }
            last = name;
            onEvent(name, payload);
            if (name === "end" || name === "deleted") {
              reader.cancel().catch(() => {});
              return last;
            }
          }
          name = "message";
          data = [];
        } else if (!line.startsWith(":")) {
          const i = line.indexOf(":");
          const field = i < 0 ? line : line.slice(0, i);
          let v = i < 0 ? "" : line.slice(i + 1);
          if (v.startsWith(" ")) v = v.slice(1);
          if (field === "event") name = v;
          else if (field === "data") data.push(v);
        }
      }
    }
  }
}

export const TERMINAL = new Set(["succeeded", "failed", "cancelled"]);
