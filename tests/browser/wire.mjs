// Bytes on the wire for a cold and a warm load of a served Lousa (`cargo xtask measure`
// serves dist/ as `cargo xtask serve` does and runs this), and the headers that make the
// warm load cheap.
//
//   node tests/browser/wire.mjs <url>

import { chromium } from "playwright-core";

const url = process.argv[2];
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  args: ["--no-sandbox", "--enable-unsafe-swiftshader", "--disable-quic", "--no-first-run"],
});
const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
const page = await context.newPage();
const cdp = await context.newCDPSession(page);
await cdp.send("Network.enable");
let bytes = 0;
const responses = new Map();
cdp.on("Network.responseReceived", (e) => responses.set(e.requestId, e.response));
cdp.on("Network.loadingFinished", (e) => {
  bytes += e.encodedDataLength;
});

async function load(first) {
  bytes = 0;
  if (first) await page.goto(url + "#perspective");
  else await page.reload();
  await page.waitForFunction(() => window.lousaHandle && window.lousaHandle.picturesDrawn() >= 1, null, { timeout: 60_000 });
  await page.waitForTimeout(1500);
  return bytes;
}

const cold = await load(true);
const wasm = [...responses.values()].find((r) => /lousa_bg\.[0-9a-f]{12}\.wasm$/.test(r.url));
const warm = await load(false);
console.log(`bytes on the wire: cold load ${(cold / 1e6).toFixed(2)} MB, warm load ${(warm / 1e3).toFixed(1)} kB`);
if (wasm) {
  const h = Object.fromEntries(Object.entries(wasm.headers).map(([k, v]) => [k.toLowerCase(), v]));
  console.log(`wasm: content-type ${h["content-type"]}, content-encoding ${h["content-encoding"]}, cache-control ${h["cache-control"]}`);
  if (h["content-encoding"] !== "br" || !String(h["cache-control"]).includes("immutable") || h["content-type"] !== "application/wasm") {
    console.log("FAIL: the wasm is not sent compressed, typed and cacheable");
    process.exitCode = 1;
  }
} else {
  console.log("FAIL: no hashed wasm was loaded");
  process.exitCode = 1;
}
await browser.close();
