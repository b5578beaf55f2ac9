// The Code panel's standalone page, opened from disk as a student opens the downloaded
// file: it draws (not one colour), logs no WebGL or console error, and the matrices it
// uploads with uniformMatrix4fv — captured here, by wrapping WebGL2 before the page runs —
// are the world view's P and V and each object's M as the native app computes them
// (`lousa matrices`, a different path from the code generator).

import { execFileSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";

const CASES = [
  ["perspective", "d=-2&p=1,0.5,-4&step=2"],
  ["shadow", "light=1.5,5,1&step=3"],
  ["shading", "l1=point&l2=dir&l3=spot&l4=point&l4p=-3,2,1"],
  ["robot", ""],
  ["particles", "n=3000&spring=0&gravity=1&ground=1&emit=box&ec=0,3,0&es=2"],
];

/** Records every uniformMatrix4fv by its uniform's name, and every WebGL error. */
function capture() {
  const proto = WebGL2RenderingContext.prototype;
  const names = new WeakMap();
  window.__uploads = [];
  const getUniformLocation = proto.getUniformLocation;
  proto.getUniformLocation = function (program, name) {
    const location = getUniformLocation.call(this, program, name);
    if (location) names.set(location, name);
    return location;
  };
  const uniformMatrix4fv = proto.uniformMatrix4fv;
  proto.uniformMatrix4fv = function (location, transpose, data) {
    window.__uploads.push({ name: names.get(location), transpose, values: Array.from(data) });
    return uniformMatrix4fv.call(this, location, transpose, data);
  };
}

function columnMajor(rows) {
  const out = [];
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) out.push(rows[r][c]);
  return out;
}

function close(got, want, what) {
  if (got.length !== 16) throw new Error(`${what}: ${got.length} numbers`);
  for (let i = 0; i < 16; i++) {
    const tolerance = 1e-4 * Math.max(1, Math.abs(want[i]));
    if (Math.abs(got[i] - want[i]) > tolerance) throw new Error(`${what}[${i}] is ${got[i]}, the app's is ${want[i]}`);
  }
}

export async function codePageTests({ test, assert, browser, decode }) {
  const bin = path.resolve(process.env.LOUSA_BIN ?? "target/debug/lousa");
  await test("the Code panel's page, opened from disk, draws the lesson's world with its P, V and M", async () => {
    assert(fs.existsSync(bin), `${bin} is missing: build the native binary first (cargo xtask test does)`);
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), "lousa-pages-"));
    const context = await browser.newContext({ viewport: { width: 1000, height: 900 } });
    try {
      for (const [lesson, state] of CASES) {
        const file = path.join(dir, `${lesson}.html`);
        execFileSync(bin, ["code", lesson, "--state", state, "--size", "800x600", "--page", "--out", file], { stdio: "pipe" });
        const expected = JSON.parse(execFileSync(bin, ["matrices", lesson, "--state", state, "--size", "800x600"], { encoding: "utf8" }));
        const world = expected.views.find((v) => v.id === "world") ?? expected.views[0];
        const matrix = (id) => world.matrices.find((m) => m.id === `${world.id}.${id}`).rows;
        const page = await context.newPage();
        const errors = [];
        page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
        page.on("pageerror", (e) => errors.push(e.message));
        await page.addInitScript(capture);
        await page.goto("file://" + file);
        await page.waitForTimeout(800);
        assert(errors.length === 0, `${lesson}: ${errors.join("; ")}`);
        assert((await page.textContent("#error")) === "", `${lesson}: the page says ${await page.textContent("#error")}`);
        const all = await page.evaluate(() => window.__uploads);
        // The first frame: up to the second upload of P (the particles' page draws on).
        const second = all.findIndex((u, i) => i > 0 && u.name === "uP");
        const uploads = second > 0 ? all.slice(0, second) : all;
        assert(uploads.every((u) => u.transpose === false), `${lesson}: a matrix uploaded transposed`);
        const named = (name) => uploads.filter((u) => u.name === name).map((u) => u.values);
        close(named("uP")[0] ?? [], columnMajor(matrix("P")), `${lesson} P`);
        close(named("uV")[0] ?? [], columnMajor(matrix("V")), `${lesson} V`);
        const models = named("uM");
        const wanted = [...world.models, ...world.shadow_models];
        assert(models.length >= world.models.length && models.length <= wanted.length, `${lesson}: ${models.length} model matrices for ${world.models.length} objects and ${world.shadow_models.length} shadows`);
        models.slice(0, world.models.length).forEach((m, i) => close(m, columnMajor(world.models[i]), `${lesson} M of object ${i + 1}`));
        // The shadows (the page draws the first of the app's passes): each one of the app's S · M.
        for (const [i, m] of models.slice(world.models.length).entries()) {
          const matches = world.shadow_models.some((rows) => {
            try { close(m, columnMajor(rows), ""); return true; } catch { return false; }
          });
          assert(matches, `${lesson}: the page's shadow ${i + 1} is none of the app's S · M`);
        }
        if (lesson === "shadow" || lesson === "perspective") assert(models.length > world.models.length, `${lesson}: no S · M drawn`);
        const canvas = decode(await page.locator("#view").screenshot());
        const [r0, g0, b0] = canvas.data;
        let differing = 0;
        for (let i = 0; i < canvas.data.length; i += 4) {
          if (Math.abs(canvas.data[i] - r0) + Math.abs(canvas.data[i + 1] - g0) + Math.abs(canvas.data[i + 2] - b0) > 30) differing += 1;
        }
        const share = differing / (canvas.width * canvas.height);
        assert(share > 0.03, `${lesson}: the page's canvas is nearly one colour (${(share * 100).toFixed(1)} % differs)`);
        if (lesson === "particles") {
          await page.waitForTimeout(1000);
          const later = decode(await page.locator("#view").screenshot());
          let moved = 0;
          for (let i = 0; i < canvas.data.length; i += 4) {
            if (Math.abs(canvas.data[i] - later.data[i]) + Math.abs(canvas.data[i + 1] - later.data[i + 1]) + Math.abs(canvas.data[i + 2] - later.data[i + 2]) > 30) moved += 1;
          }
          assert(moved > 200, `particles: the listing's frame() did not move the points (${moved} pixels changed)`);
          assert(second > 0, "particles: the page does not draw on");
        }
        const aspect = canvas.width / canvas.height;
        assert(Math.abs(aspect - 4 / 3) < 0.02, `${lesson}: the canvas is ${canvas.width}×${canvas.height}, not the view's 4:3`);
        await page.close();
      }
    } finally {
      await context.close();
      fs.rmSync(dir, { recursive: true, force: true });
    }
  });
}
