// Where Lousa's start-up time goes in headless Chromium: the page's performance marks
// (wasm compiled, app started, first 3D picture), median of a few fresh loads.
//
//   node tests/browser/startup.mjs <dist dir> [runs]

import { chromium } from "playwright-core";
import http from "node:http";
import fs from "node:fs";
import path from "node:path";

const dist = path.resolve(process.argv[2] ?? "dist");
const runs = Number(process.argv[3] ?? 5);
const types = { ".html": "text/html", ".js": "text/javascript", ".wasm": "application/wasm", ".css": "text/css" };
const server = http.createServer((req, res) => {
  const u = new URL(req.url, "http://x");
  const f = path.join(dist, u.pathname.endsWith("/") ? u.pathname + "index.html" : u.pathname);
  if (!f.startsWith(dist) || !fs.existsSync(f)) {
    res.writeHead(404).end();
    return;
  }
  res.writeHead(200, { "Content-Type": types[path.extname(f)] ?? "application/octet-stream" });
  fs.createReadStream(f).pipe(res);
});
await new Promise((r) => server.listen(0, "127.0.0.1", r));
const url = `http://127.0.0.1:${server.address().port}/`;
const names = [
  "lousa-wasm-ready",
  "lousa-app-started",
  "lousa-pass-0-start",
  "lousa-pass-0-end",
  "lousa-pass-1-start",
  "lousa-pass-1-end",
  "lousa-first-picture-prepared",
  "lousa-pass-2-start",
  "first picture",
];
const all = names.map(() => []);
for (let i = 0; i < runs; i++) {
  const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: ["--no-sandbox", "--enable-unsafe-swiftshader", "--disable-quic"] });
  const page = await (await browser.newContext({ viewport: { width: 1000, height: 600 } })).newPage();
  await page.goto(url);
  await page.waitForFunction(() => window.lousaFirstFrameMs !== undefined, null, { timeout: 60_000 });
  const marks = await page.evaluate(() => Object.fromEntries(performance.getEntriesByType("mark").map((m) => [m.name, m.startTime])));
  const first = await page.evaluate(() => window.lousaFirstFrameMs);
  names.forEach((n, k) => all[k].push(n === "first picture" ? first : marks[n] ?? NaN));
  await browser.close();
}
server.close();
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
names.forEach((n, k) => console.log(`${n.padEnd(20)} ${median(all[k]).toFixed(0)} ms after navigation (median of ${runs})`));
