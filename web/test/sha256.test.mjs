// node --test web/test: the page's incremental SHA-256 against node's crypto.
import { createHash } from "node:crypto";
import { test } from "node:test";
import assert from "node:assert/strict";
import { Sha256 } from "../src/sha256.js";

test("incremental sha256 equals node:crypto for every piece size and length", () => {
  for (const n of [0, 1, 55, 56, 63, 64, 65, 119, 120, 1000, 100003]) {
    const data = new Uint8Array(n).map((_, i) => (i * 31 + 7) & 255);
    for (const piece of [1, 7, 64, 1000, 1 << 20]) {
      const h = new Sha256();
      for (let o = 0; o < n; o += piece) h.update(data.subarray(o, o + piece));
      assert.equal(h.hex(), createHash("sha256").update(data).digest("hex"), `n=${n} piece=${piece}`);
    }
  }
});
