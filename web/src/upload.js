// Chunked, resumable uploads: POST /v1/uploads, PUT chunks with Content-Range, POST
// .../complete. The upload id is kept in localStorage under the file's name, size,
// mtime and sha256, so a reload (or a dropped connection) continues from the offset
// the service reports instead of starting again.
import { sha256File } from "./sha256.js";

const CHUNK = 8 << 20;
const RETRIES = 6;

function resumeKey(file, sha) {
  return `hullscan-upload:${file.name}:${file.size}:${file.lastModified}:${sha}`;
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function findResumable(api, key) {
  const id = localStorage.getItem(key);
  if (!id) return null;
  try {
    const up = await api.request("GET", `/v1/uploads/${id}`);
    if (up.status === "failed" || up.job_id) throw new Error("not reusable");
    return up;
  } catch (e) {
    if (e.status === 401) throw e;
    localStorage.removeItem(key);
    return null;
  }
}

// onProgress(phase, done, total): phase "hashing" | "uploading" | "done"
export async function uploadFile(api, file, onProgress = () => {}) {
  const sha = await sha256File(file, (d, t) => onProgress("hashing", d, t));
  const key = resumeKey(file, sha);
  let up = await findResumable(api, key);
  if (!up) {
    up = await api.request("POST", "/v1/uploads", {
      json: { filename: file.name, size: file.size, sha256: sha }, ok: [201],
    });
    localStorage.setItem(key, up.id);
  }
  const chunk = Math.max(Math.min(CHUNK, up.chunk_max_bytes), up.chunk_min_bytes, 1);
  let off = up.received;
  let failures = 0;
  while (up.status === "receiving" && off < file.size) {
    onProgress("uploading", off, file.size);
    const end = Math.min(off + chunk, file.size);
    try {
      const r = await api.request("PUT", `/v1/uploads/${up.id}`, {
        body: file.slice(off, end), ok: [200, 409],
        headers: { "Content-Range": `bytes ${off}-${end - 1}/${file.size}`,
          "Content-Type": "application/octet-stream" },
      });
      if (r.code) { // 409: another attempt got further; follow the service's offset
        off = await offset(api, up.id);
        continue;
      }
      off = r.received;
      failures = 0;
    } catch (e) {
      if (e.status && e.status !== 409) throw e;
      if (++failures > RETRIES) throw e;
      await sleep(Math.min(200 * 2 ** failures, 5000));
      off = await offset(api, up.id);
    }
  }
  if (up.status === "receiving") {
    up = await api.request("POST", `/v1/uploads/${up.id}/complete`);
  }
  onProgress("done", file.size, file.size);
  return { upload: up, forget: () => localStorage.removeItem(key) };
}

async function offset(api, id) {
  const r = await api.request("HEAD", `/v1/uploads/${id}`);
  return Number(r.headers.get("Upload-Offset"));
}
