// The particles' CPU step in headless Chromium (the release wasm): ns per particle-step of
// every integrator at 10k, 100k and 1M particles, as `lousa bench particles --json` prints
// natively. Run by `cargo xtask bench`.
//
//   node tests/browser/bench.mjs <dist dir> <field state>

import { chromium } from "playwright-core";
import http from "node:http";
import fs from "node:fs";
import path from "node:path";

const distDir = path.resolve(process.argv[2] ?? "dist");
const field = process.argv[3] ?? "spring=0&gravity=1&att=2&drag=1&emit=box&es=4&speed=1";
const types = { ".html": "text/html", ".js": "text/javascript", ".wasm": "application/wasm", ".css": "text/css" };

const server = http.createServer((req, res) => {
  const url = new URL(req.url, "http://x");
  const file = path.join(distDir, url.pathname === "/" ? "index.html" : decodeURIComponent(url.pathname));
  if (!file.startsWith(distDir) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
    res.writeHead(404).end();
    return;
  }
  res.writeHead(200, { "Content-Type": types[path.extname(file)] ?? "application/octet-stream" });
  fs.createReadStream(file).pipe(res);
});
await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
const base = `http://127.0.0.1:${server.address().port}/`;

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  args: ["--no-sandbox", "--enable-unsafe-swiftshader", "--no-first-run", "--disable-background-networking"],
  headless: true,
});
const page = await browser.newPage();
// An empty lesson keeps the page's own work small while the step is timed.
await page.goto(base + "#particles?n=0");
await page.waitForFunction(() => window.lousaHandle !== undefined, null, { timeout: 60_000 });
for (const integrator of ["euler", "symplectic", "verlet", "rk4"]) {
  for (const [count, steps] of [[10_000, 400], [100_000, 60], [1_000_000, 8]]) {
    const state = `${field}&int=${integrator}&n=${count}`;
    const json = await page.evaluate(([s, n]) => window.lousaHandle.benchParticles(s, n), [state, steps]);
    console.log(json);
  }
}
await browser.close();
server.close();
