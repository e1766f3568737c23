// The hullscan web page: sign in with an API key, then #/ (uploads and jobs) and
// #/jobs/<id> (one job). The key stays in this browser's localStorage until sign-out.
import { Api } from "./api.js";
import { jobView } from "./job.js";
import { jobsView } from "./jobs.js";
import { h } from "./util.js";

const KEY = "hullscan-api-key";
const root = document.getElementById("app");
const who = document.getElementById("who");
const signout = document.getElementById("signout");
let api = null;
let teardown = null;

function signinView(message = "") {
  const input = h("input", { id: "key", type: "password", placeholder: "hs_…", autocomplete: "off",
    size: "60" });
  const msg = h("div", { id: "signin-message", class: "message bad" }, message);
  const form = h("form", { id: "signin", class: "card" }, h("h2", {}, "Sign in"),
    h("p", {}, "Paste an API key (", h("code", {}, "hullscan keys create <tenant>"), ")."),
    input, " ", h("button", { type: "submit" }, "Sign in"), msg);
  form.addEventListener("submit", async (e) => {
    e.preventDefault();
    const candidate = new Api(input.value.trim());
    try {
      const t = await candidate.tenant();
      localStorage.setItem(KEY, candidate.key);
      signedIn(candidate, t);
    } catch (err) {
      msg.textContent = err.status === 401 ? "this key is not valid" : err.message;
    }
  });
  root.replaceChildren(form);
  who.textContent = "";
  signout.hidden = true;
  input.focus();
}

function signedIn(a, tenant) {
  api = a;
  who.textContent = `tenant ${tenant.name}`;
  signout.hidden = false;
  route();
}

function route() {
  if (!api) return;
  if (teardown) teardown();
  const m = location.hash.match(/^#\/jobs\/([0-9a-zA-Z_-]+)/);
  teardown = m ? jobView(api, root, m[1]) : jobsView(api, root);
}

signout.addEventListener("click", () => {
  localStorage.removeItem(KEY);
  if (teardown) teardown();
  teardown = null;
  api = null;
  signinView();
});
window.addEventListener("hashchange", route);

const saved = localStorage.getItem(KEY);
if (saved) {
  const a = new Api(saved);
  a.tenant().then((t) => signedIn(a, t)).catch(() => {
    localStorage.removeItem(KEY);
    signinView("the saved key no longer works; sign in again");
  });
} else {
  signinView();
}
