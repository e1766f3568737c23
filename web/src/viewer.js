// The 3-D view of a job: the mesh coloured by signed deviation (three.js).
// Deviation values come from the mesh's own "deviation" vertex property when it has
// one, else from the nearest point of deviation.ply (a uniform-grid search); with no
// mesh, the deviation cloud itself is drawn as points.
import {
  Color, DirectionalLight, DoubleSide, Float32BufferAttribute,
  HemisphereLight, Mesh, MeshLambertMaterial, PerspectiveCamera, Points, PointsMaterial,
  Scene, Vector3, WebGLRenderer,
} from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { PLYLoader } from "three/examples/jsm/loaders/PLYLoader.js";

const LOW = new Color("#2166ac");
const MID = new Color("#f7f7f7");
const HIGH = new Color("#b2182b");
const GREY = new Color("#9aa3ab");

export function colourFor(d, range, out = new Color()) {
  if (!Number.isFinite(d)) return out.copy(GREY);
  const t = Math.max(-1, Math.min(1, d / range));
  return t < 0 ? out.copy(MID).lerp(LOW, -t) : out.copy(MID).lerp(HIGH, t);
}

function hasVertexProperty(buffer, name) {
  const head = new TextDecoder().decode(new Uint8Array(buffer, 0, Math.min(buffer.byteLength, 4096)));
  const end = head.indexOf("end_header");
  return new RegExp(`property\\s+\\w+\\s+${name}\\s`).test(end < 0 ? head : head.slice(0, end));
}

function parsePly(buffer) {
  const loader = new PLYLoader();
  if (hasVertexProperty(buffer, "deviation")) {
    loader.setCustomPropertyNameMapping({ deviation: ["deviation"] });
  }
  const geom = loader.parse(buffer);
  // PLYLoader keeps double properties as Float64Array (or plain arrays): WebGL
  // needs Float32Array
  for (const [name, attr] of Object.entries(geom.attributes)) {
    if (!attr.array.length) geom.deleteAttribute(name);
    else if (!ArrayBuffer.isView(attr.array) || attr.array instanceof Float64Array) {
      geom.setAttribute(name, new Float32BufferAttribute(Float32Array.from(attr.array), attr.itemSize));
    }
  }
  return geom;
}

// For every position of `pos` (Float32Array xyz), the deviation of the nearest point of
// `cloud` within `maxDist`, else NaN.
export function nearestDeviation(pos, cloudPos, cloudDev, maxDist) {
  const cell = maxDist;
  const grid = new Map();
  const key = (i, j, k) => `${i},${j},${k}`;
  for (let p = 0; p < cloudDev.length; p++) {
    const k = key(Math.floor(cloudPos[3 * p] / cell), Math.floor(cloudPos[3 * p + 1] / cell),
      Math.floor(cloudPos[3 * p + 2] / cell));
    let list = grid.get(k);
    if (!list) grid.set(k, (list = []));
    list.push(p);
  }
  const out = new Float32Array(pos.length / 3);
  for (let v = 0; v < out.length; v++) {
    const x = pos[3 * v]; const y = pos[3 * v + 1]; const z = pos[3 * v + 2];
    const ci = Math.floor(x / cell); const cj = Math.floor(y / cell); const ck = Math.floor(z / cell);
    let best = maxDist * maxDist; let bestDev = NaN;
    for (let a = -1; a <= 1; a++) for (let b = -1; b <= 1; b++) for (let c = -1; c <= 1; c++) {
      const list = grid.get(key(ci + a, cj + b, ck + c));
      if (!list) continue;
      for (const p of list) {
        const dx = cloudPos[3 * p] - x; const dy = cloudPos[3 * p + 1] - y; const dz = cloudPos[3 * p + 2] - z;
        const d2 = dx * dx + dy * dy + dz * dz;
        if (d2 < best) { best = d2; bestDev = cloudDev[p]; }
      }
    }
    out[v] = bestDev;
  }
  return out;
}

function robustRange(values) {
  const finite = Array.from(values).filter(Number.isFinite);
  if (!finite.length) return 1;
  const step = Math.max(1, Math.floor(finite.length / 20000));
  const s = finite.filter((_, i) => i % step === 0).map(Math.abs).sort((a, b) => a - b);
  return Math.max(s[Math.floor(0.99 * (s.length - 1))], 1e-6);
}

// container: element to draw in; mesh/deviation: ArrayBuffers of mesh.ply /
// deviation.ply (either may be null); range: colour range ± mm (null: from the data).
export function showDeviation(container, { mesh, deviation, range }) {
  const scene = new Scene();
  scene.background = new Color("#ffffff");
  let geom; let object; let dev = null;
  const cloud = deviation ? parsePly(deviation) : null;
  if (mesh) {
    geom = parsePly(mesh);
    if (geom.getAttribute("deviation")) dev = geom.getAttribute("deviation").array;
  } else if (cloud) {
    geom = cloud;
  } else {
    throw new Error("no mesh.ply or deviation.ply to show");
  }
  geom.computeBoundingBox();
  const box = geom.boundingBox;
  const centre = box.getCenter(new Vector3());
  const size = box.getSize(new Vector3()).length() || 1;
  const pos = geom.getAttribute("position").array;
  if (!dev && cloud) {
    dev = cloud === geom ? cloud.getAttribute("deviation").array
      : nearestDeviation(pos, cloud.getAttribute("position").array,
        cloud.getAttribute("deviation").array, size / 100);
  }
  const r = range || (dev ? robustRange(dev) : 1);
  const n = pos.length / 3;
  const colours = new Float32Array(3 * n);
  const c = new Color();
  let coloured = 0;
  for (let v = 0; v < n; v++) {
    colourFor(dev ? dev[v] : NaN, r, c);
    if (dev && Number.isFinite(dev[v])) coloured++;
    colours[3 * v] = c.r; colours[3 * v + 1] = c.g; colours[3 * v + 2] = c.b;
  }
  geom.setAttribute("color", new Float32BufferAttribute(colours, 3));
  geom.translate(-centre.x, -centre.y, -centre.z);
  if (geom.index || mesh) {
    if (!geom.getAttribute("normal")) geom.computeVertexNormals();
    object = new Mesh(geom, new MeshLambertMaterial({ vertexColors: true, side: DoubleSide }));
  } else {
    object = new Points(geom, new PointsMaterial({ vertexColors: true, size: size / 400 }));
  }
  scene.add(object);
  scene.add(new HemisphereLight(0xffffff, 0x9aa0a6, 1.1));

  const w = container.clientWidth || 800;
  const h = container.clientHeight || 500;
  const camera = new PerspectiveCamera(40, w / h, size / 1000, size * 20);
  camera.position.set(1, -1, 0.8).normalize().multiplyScalar(size * 0.95);
  camera.up.set(0, 0, 1);
  camera.lookAt(0, 0, 0);
  const headlight = new DirectionalLight(0xffffff, 1.6); // lights what the camera sees
  headlight.position.set(0.3, 0.5, 1);
  camera.add(headlight);
  scene.add(camera);
  const renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.setSize(w, h);
  container.replaceChildren(renderer.domElement);
  const controls = new OrbitControls(camera, renderer.domElement);
  const draw = () => renderer.render(scene, camera);
  controls.addEventListener("change", draw);
  draw();
  container.dataset.state = "ready";
  container.dataset.vertices = String(n);
  container.dataset.coloured = String(coloured);
  container.dataset.range = String(r);
  return {
    range: r, vertices: n, coloured,
    dispose() { controls.dispose(); renderer.dispose(); geom.dispose(); },
  };
}

