// The live page in a real browser, for the tests: Debian's headless Chromium driven by
// puppeteer-core. It loads the page, waits for the vehicle and for `components` rows in the
// Health table, takes a screenshot, waits, takes another (and one each at 1400 and 1024 px
// wide), then waits for the page to say the mission ended, and prints one JSON object:
//   {"components":[...],"first":{"vehicle":{x,y},"screen":[px,py],"frames":N,"inked":N,
//    "strip":{time,warp,sog,stw,heading,dist,eta,planner,outcome},"mission":{...}},
//    "second":{...},"end":{"status":TEXT,"strip":{...},"stale":[...]},
//    "messages":N,"errors":[...],"screenshots":[FILE, ...]}
//   node live_page_check.mjs URL OUT_DIR COMPONENTS [CHROMIUM]
import puppeteer from "puppeteer-core";

const [url, outDir, componentsText, chromium] = process.argv.slice(2);
const wanted = Number(componentsText);
const STALE_WAIT_MS = 4500;  // over the page's 3 s
const browser = await puppeteer.launch({
  executablePath: chromium || "/usr/lib/chromium/chromium-headless-shell",
  headless: "shell",
  args: ["--no-sandbox", "--disable-gpu", "--window-size=1280,800"],
  defaultViewport: { width: 1280, height: 800 },
});
const errors = [];
const out = { components: [], first: null, second: null, messages: 0, errors, screenshots: [] };
try {
  const page = await browser.newPage();
  // Once the mission ended the bridge is gone, and the page's retries are refused: expected.
  let ended = false;
  page.on("console", (m) => {
    if (m.type() !== "error") return;
    if (ended && m.text().includes("ERR_CONNECTION_REFUSED")) return;
    errors.push("console: " + m.text());
  });
  page.on("pageerror", (e) => errors.push("page: " + String(e)));
  page.on("requestfailed", (r) => errors.push("request failed: " + r.url()));
  page.on("response", (r) => { if (r.status() >= 400) errors.push(`HTTP ${r.status()}: ${r.url()}`); });
  await page.goto(url, { waitUntil: "load", timeout: 30000 });
  await page.waitForFunction(
    (n) => window.tautMap && window.tautMap.vehicle() && window.tautMap.components().length >= n,
    { timeout: 60000, polling: 200 }, wanted);
  const look = async (name) => {
    const file = `${outDir}/${name}`;
    await page.screenshot({ path: file });
    out.screenshots.push(file);
    return page.evaluate(() => ({
      vehicle: window.tautMap.vehicle(), screen: window.tautMap.vehicleOnScreen(),
      frames: window.tautMap.frames(), inked: window.tautMap.inkedPixels(),
      strip: window.tautMap.strip(), mission: window.tautMap.mission(),
    }));
  };
  await new Promise((r) => setTimeout(r, 1000));  // let the first layers draw
  out.first = await look("live-view-1.png");
  await new Promise((r) => setTimeout(r, 5000));
  out.second = await look("live-view-2.png");
  out.components = await page.evaluate(() => window.tautMap.components());
  out.messages = await page.evaluate(() => window.tautMap.messages());
  // The side panel at the widths of docs/live-view.md's screenshots.
  for (const [width, height] of [[1400, 900], [1024, 768]]) {
    await page.setViewport({ width, height });
    await new Promise((r) => setTimeout(r, 700));
    const file = `${outDir}/live-view-${width}.png`;
    await page.screenshot({ path: file });
    out.screenshots.push(file);
    out[`clipped${width}`] = await page.evaluate(() => {
      const side = document.getElementById("side").getBoundingClientRect();
      const table = document.getElementById("health").getBoundingClientRect();
      return table.right > side.right + 1;
    });
  }
  await page.waitForFunction(() => window.tautMap.status().startsWith("mission ended"),
    { timeout: 240000, polling: 250 });
  ended = true;
  await new Promise((r) => setTimeout(r, STALE_WAIT_MS));  // the rows grey once Health stops
  out.end = await page.evaluate(() => ({
    status: window.tautMap.status(), strip: window.tautMap.strip(),
    stale: window.tautMap.staleComponents(),
  }));
  await page.screenshot({ path: `${outDir}/live-view-end.png` });
  out.screenshots.push(`${outDir}/live-view-end.png`);
} catch (e) {
  errors.push("check: " + String(e));
} finally {
  await browser.close();
}
console.log(JSON.stringify(out));
