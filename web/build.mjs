// Builds the page into ../api/static (committed, so the service needs no npm):
//   app.js     src/main.js and three.js, bundled and minified by esbuild (no source map)
//   app.css    src/style.css, minified
//   index.html src/index.html with content hashes in the asset URLs
//   build.json the sha256 of every source file and of package-lock.json
// `node build.mjs --check` builds into a temporary directory and fails if the
// committed files differ.
import { createHash } from "node:crypto";
import { mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync, mkdirSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, relative } from "node:path";
import { fileURLToPath } from "node:url";
import * as esbuild from "esbuild";

const here = dirname(fileURLToPath(import.meta.url));
const src = join(here, "src");
const target = join(here, "..", "api", "static");
const check = process.argv.includes("--check");
const sha = (b) => createHash("sha256").update(b).digest("hex");

export function sourceDigests() {
  const out = {};
  for (const f of readdirSync(src).sort()) out[`src/${f}`] = sha(readFileSync(join(src, f)));
  out["package-lock.json"] = sha(readFileSync(join(here, "package-lock.json")));
  return out;
}

async function build(outdir) {
  mkdirSync(outdir, { recursive: true });
  const common = { bundle: true, minify: true, sourcemap: false, legalComments: "none",
    logLevel: "warning", target: ["chrome110", "firefox110", "safari16"] };
  await esbuild.build({ ...common, entryPoints: [join(src, "main.js")], format: "esm",
    outfile: join(outdir, "app.js") });
  await esbuild.build({ ...common, entryPoints: [join(src, "style.css")],
    outfile: join(outdir, "app.css") });
  const js = readFileSync(join(outdir, "app.js"));
  const css = readFileSync(join(outdir, "app.css"));
  const page = readFileSync(join(src, "index.html"), "utf8")
    .replace("__JS_HASH__", sha(js).slice(0, 12)).replace("__CSS_HASH__", sha(css).slice(0, 12));
  writeFileSync(join(outdir, "index.html"), page);
  writeFileSync(join(outdir, "build.json"), JSON.stringify({ sources: sourceDigests(),
    outputs: { "app.js": sha(js), "app.css": sha(css), "index.html": sha(page) } }, null, 1) + "\n");
}

if (check) {
  const tmp = mkdtempSync(join(tmpdir(), "hullscan-web-"));
  try {
    await build(tmp);
    const stale = ["app.js", "app.css", "index.html", "build.json"].filter((f) => {
      try { return !readFileSync(join(tmp, f)).equals(readFileSync(join(target, f))); }
      catch (_) { return true; }
    });
    if (stale.length) {
      console.error(`stale: ${stale.map((f) => relative(process.cwd(), join(target, f))).join(", ")}; run npm run build`);
      process.exit(1);
    }
    console.log("api/static is up to date");
  } finally {
    rmSync(tmp, { recursive: true, force: true });
  }
} else {
  await build(target);
  const size = ["app.js", "app.css", "index.html"].map((f) => readFileSync(join(target, f)).length)
    .reduce((a, b) => a + b, 0);
  console.log(`built ${relative(process.cwd(), target)} (${(size / 1024).toFixed(0)} KiB)`);
}
