import { createRequire } from "node:module";
import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, test } from "vitest";
import { scrollThroughCharts } from "./chartsSupport.ts";
import { ARTIFACTS, BASE_URL, CHROMIUM, SKIP_REASON, launch } from "./support.ts";

const AXE_PATH = createRequire(import.meta.url).resolve("axe-core/axe.min.js");

interface AxeViolation { id: string; impact: string | null; help: string; nodes: { target: unknown }[] }

/** Serious/critical axe violations of the page outside the chart panel (tests/e2e/charts* own that). */
async function seriousViolations(page: Page): Promise<string[]> {
  await page.addScriptTag({ path: AXE_PATH });
  const violations = await page.evaluate(async () => {
    const axe = (window as unknown as { axe: { run: (ctx: unknown) => Promise<{ violations: AxeViolation[] }> } }).axe;
    return (await axe.run({ include: [["body"]], exclude: [["#charts"]] })).violations;
  });
  return violations.filter((v) => v.impact === "serious" || v.impact === "critical")
    .map((v) => `${v.impact} ${v.id}: ${v.help} at ${JSON.stringify(v.nodes.slice(0, 5).map((n) => n.target))}`);
}

describe.skipIf(CHROMIUM === null)(`accessibility and layout (${CHROMIUM === null ? SKIP_REASON : "Chromium"})`, () => {
  let browser: Browser;
  beforeAll(async () => { browser = await launch(); });
  afterAll(async () => { await browser.close(); });

  for (const scheme of ["light", "dark"] as const) {
    test(`axe-core finds no serious or critical violation (${scheme} scheme, invalid field, garbage URL)`, async () => {
      // bypassCSP only so that axe can be injected; the CSP itself is asserted in page.test.ts.
      const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, colorScheme: scheme, bypassCSP: true });
      await page.goto(`${BASE_URL}?z1=abc&zz=1`);
      await page.waitForSelector("[data-result='pump.flow']");
      await page.fill("input[name='z2']", "300");
      await page.click(".method summary");
      expect(await seriousViolations(page)).toEqual([]);
      await page.close();
    });
  }

  for (const [width, height] of [[1280, 800], [390, 844]] as const) {
    test(`at ${width}×${height} the page does not scroll sideways; full-page screenshot saved`, async () => {
      const page = await browser.newPage({ viewport: { width, height } });
      await page.goto(BASE_URL);
      await page.waitForSelector("[data-result='pump.flow']");
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
      expect(overflow).toBeLessThanOrEqual(0);
      // The whole page with its charts drawn. A capture beyond the viewport shows what the
      // browser skips rendering off-screen (content-visibility: auto) as blank: render all.
      await page.locator("#charts").scrollIntoViewIfNeeded();
      await page.waitForSelector("#charts[data-charts=ready]");
      await scrollThroughCharts(page);
      await page.addStyleTag({ content: "#results, #checks, #method { content-visibility: visible !important; }" });
      await page.evaluate(() => window.scrollTo(0, 0)); // the sticky form at its place at the top
      await page.waitForTimeout(500);
      await page.screenshot({ path: `${ARTIFACTS}/page-${width}x${height}.png`, fullPage: true });
      await page.close();
    });
  }
});
