// Screenshots of every lesson as a user sees them, for looking at before calling UI work
// done: 1440×900 and 1280×720 desktops and a 390×844 touch phone, in Portuguese and English.
//
//   node tests/browser/shots.mjs <dist dir> <out dir> [lesson ...]
//
// Serves <dist dir> on 127.0.0.1 and writes <out dir>/<lesson>-<lang>-<width>x<height>.png.
// LOUSA_SHOT_QUERY (e.g. "present=1") is added to every link; LOUSA_SHOT_SIZES="1280x720"
// keeps only those sizes; LOUSA_SHOT_THEME=light opens the app in the light theme;
// LOUSA_SHOT_SCROLL=<px> scrolls the views' column (the whole page on a phone) by that much
// first (to see what lies below the views: the Code panel, the explanation).

import { chromium } from "playwright-core";
import http from "node:http";
import fs from "node:fs";
import path from "node:path";

const distDir = path.resolve(process.argv[2] ?? "dist");
const outDir = path.resolve(process.argv[3] ?? "shots");
const only = process.argv.slice(4);
const lessons = only.length
  ? only
  : ["perspective", "shadow", "ortho", "frustum", "oblique", "instances", "robot", "shading", "particles"];
const extraQuery = process.env.LOUSA_SHOT_QUERY ? `&${process.env.LOUSA_SHOT_QUERY}` : "";
// LOUSA_SHOT_SIZES=1280x720,390x844,… takes any sizes (under 600 px wide: a touch phone).
const sizes = process.env.LOUSA_SHOT_SIZES
  ? process.env.LOUSA_SHOT_SIZES.split(",").map((s) => {
      const [width, height] = s.split("x").map(Number);
      return { width, height, mobile: width < 600 };
    })
  : [
      { width: 1440, height: 900, mobile: false },
      { width: 1280, height: 720, mobile: false },
      { width: 390, height: 844, mobile: true },
    ];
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
fs.mkdirSync(outDir, { recursive: true });

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  args: ["--no-sandbox", "--enable-unsafe-swiftshader", "--disable-quic", "--no-first-run"],
});
try {
  for (const size of sizes) {
    const context = await browser.newContext({
      viewport: { width: size.width, height: size.height },
      isMobile: size.mobile,
      hasTouch: size.mobile,
      deviceScaleFactor: 1,
    });
    if (process.env.LOUSA_SHOT_THEME) {
      await context.addInitScript((theme) => localStorage.setItem("lousa.theme", theme), process.env.LOUSA_SHOT_THEME);
    }
    for (const [lesson, lang] of lessons.flatMap((l) => [[l, "pt"], [l, "en"]])) {
      const page = await context.newPage();
      await page.goto(`${base}#${lesson}?lang=${lang}${extraQuery}`);
      await page.waitForFunction(
        () => window.lousaProblem || (window.lousaHandle && window.lousaHandle.picturesDrawn() >= 1),
        null,
        { timeout: 60_000 },
      );
      await page.waitForTimeout(800);
      if (process.env.LOUSA_SHOT_SCROLL && size.mobile) {
        // One finger up the page, as a student scrolls (a swipe moves about 400 px).
        const cdp = await context.newCDPSession(page);
        for (let left = Number(process.env.LOUSA_SHOT_SCROLL); left > 0; left -= 400) {
          const x = size.width * 0.5;
          await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: [{ x, y: size.height * 0.75 }] });
          for (let i = 1; i <= 8; i++) {
            const y = size.height * 0.75 - (400 * i) / 8;
            await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: [{ x, y }] });
            await page.waitForTimeout(30);
          }
          await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
          await page.waitForTimeout(300);
        }
        await page.waitForTimeout(800);
      } else if (process.env.LOUSA_SHOT_SCROLL) {
        // Over the top of the views' column (a view itself takes the wheel to zoom).
        await page.mouse.move(size.width * 0.3, 48);
        await page.mouse.wheel(0, Number(process.env.LOUSA_SHOT_SCROLL));
        await page.waitForTimeout(800);
      }
      const file = path.join(outDir, `${lesson}-${lang}-${size.width}x${size.height}.png`);
      await page.screenshot({ path: file });
      console.log(file);
      await page.close();
    }
    await context.close();
  }
} finally {
  await browser.close();
  server.close();
}
