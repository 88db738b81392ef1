import type { Browser } from "playwright-core";
import { afterAll, beforeAll, describe, expect, test } from "vitest";
import { BASE_URL, CHROMIUM, SKIP_REASON, launch, watchErrors } from "./support.ts";
import { cspViolations, expectDesignShown, expectNoBadNumbers, shownTexts, watchCsp } from "./pageSupport.ts";

describe.skipIf(CHROMIUM === null)(`calculator page (${CHROMIUM === null ? SKIP_REASON : "Chromium"})`, () => {
  let browser: Browser;
  beforeAll(async () => { browser = await launch(); });
  afterAll(async () => { await browser.close(); });

  async function open(query = "") {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    const errors = watchErrors(page);
    const dialogs: string[] = [];
    page.on("dialog", (d) => { dialogs.push(d.message()); void d.dismiss(); });
    await watchCsp(page);
    await page.goto(`${BASE_URL}${query}`);
    await page.waitForSelector("[data-result='pump.flow']");
    return { page, errors, dialogs };
  }

  test("load: the default design's results equal evaluateDesign(DEFAULTS), no console error, no CSP violation", async () => {
    const { page, errors } = await open();
    await expectDesignShown(page, {});
    expect(await page.locator("form input").evaluateAll((els) => els.map((e) => e.getAttribute("name"))))
      .toEqual(["z1", "z2", "m", "x1", "x2", "alpha", "haStar", "cStar", "rhoFStar", "b", "n", "z0"]);
    await expectNoBadNumbers(page);
    expect(await cspViolations(page)).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  });

  test("load: the paper's V design shows its undercut and interference in the checks", async () => {
    const { page } = await open();
    const ids = await page.$$eval("[data-check]", (els) => els.map((e) => e.getAttribute("data-check")));
    expect(ids).toEqual(expect.arrayContaining(["interferenceA", "interferenceB", "undercut1", "undercut2"]));
    const levels = await page.$$eval("[data-check]", (els) => els.map((e) => e.getAttribute("data-level")));
    expect(levels).toEqual([...levels].sort());
    const missing = page.locator("[data-result='sliding.A1']");
    expect(await missing.textContent()).toBe("—");
    expect(await missing.getAttribute("title")).toMatch(/Interference at A/);
    await page.close();
  });

  test("a check's Apply button sets its input: undercut1 → x1 = 0.24, the field, results and URL follow", async () => {
    const { page } = await open();
    await page.locator("[data-check='undercut1'] button.apply-fix").click();
    expect(await page.inputValue("input[name=x1]")).toBe("0.24");
    expect(await page.evaluate(() => document.activeElement?.getAttribute("name"))).toBe("x1");
    await expectDesignShown(page, { x1: 0.24 });
    const ids = await page.$$eval("[data-check]", (els) => els.map((e) => e.getAttribute("data-check")));
    expect(ids).not.toContain("undercut1");
    await expect.poll(() => new URL(page.url()).searchParams.get("x1")).toBe("0.24");
    await page.close();
  });

  test("edit a field: the results update and the URL gains the key; reload restores the design", async () => {
    const { page, errors } = await open();
    await page.fill("input[name='z1']", "15");
    await expectDesignShown(page, { z1: 15 });
    await expect.poll(() => page.url()).toMatch(/\?z1=15$/);
    await page.reload();
    await page.waitForSelector("[data-result='pump.flow']");
    expect(await page.inputValue("input[name='z1']")).toBe("15");
    await expectDesignShown(page, { z1: 15 });
    expect(errors).toEqual([]);
    await page.close();
  });

  test("the URL keeps sweep ranges from the link while the user edits; no request leaves the host", async () => {
    const page = await browser.newPage();
    const foreign: string[] = [];
    page.on("request", (r) => { if (!r.url().startsWith(new URL(BASE_URL).origin)) foreign.push(r.url()); });
    await page.goto(`${BASE_URL}?z1=15&f3=8~30`);
    await page.waitForSelector("[data-result='pump.flow']");
    await page.fill("input[name='b']", "30");
    await expect.poll(() => page.url()).toMatch(/\?z1=15&b=30&f3=8~30$/);
    expect(foreign).toEqual([]);
    await page.close();
  });

  test("open a URL with parameters: the form and the results match", async () => {
    const { page } = await open("?z1=17&z2=21&x1=0.25&m=3&n=1500");
    for (const [k, v] of [["z1", "17"], ["z2", "21"], ["x1", "0.25"], ["m", "3"], ["n", "1500"], ["x2", "-0.08"]]) {
      expect(await page.inputValue(`input[name='${k}']`), k).toBe(v);
    }
    await expectDesignShown(page, { z1: 17, z2: 21, x1: 0.25, m: 3, n: 1500 });
    expect(await page.locator("#url-notice").isHidden()).toBe(true);
    await page.close();
  });

  test("open a URL with garbage: the page renders, the notice names the ignored keys, nothing is injected", async () => {
    const { page, errors, dialogs } = await open("?z1=abc&m=-5&alpha=%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E&zz=1");
    await expectDesignShown(page, {});
    const notice = (await page.locator("#url-notice").textContent()) ?? "";
    for (const key of ["z1", "m", "alpha", "zz"]) expect(notice).toContain(key);
    expect(notice).toContain("<img src=x onerror=alert(1)>");
    expect(await page.locator("img").count()).toBe(0);
    await page.waitForTimeout(300);
    expect(dialogs).toEqual([]);
    await expectNoBadNumbers(page);
    expect(errors).toEqual([]);
    await page.close();
  });

  test("type an invalid value: the field message names the limit, the results and charts stay and are marked stale", async () => {
    const { page } = await open();
    const before = await shownTexts(page);
    await page.fill("input[name='z1']", "4");
    await expect.poll(() => page.textContent("#err-z1")).toContain("z1 must be an integer from 5 to 200; got 4");
    expect(await page.getAttribute("#results", "data-stale")).toBe("true");
    expect(await page.locator("#results .stale-note").textContent()).toMatch(/Stale: these results .*z1/);
    // The charts too show the last valid design, and say so above them.
    expect(await page.getAttribute("#charts", "data-stale")).toBe("true");
    expect(await page.locator("#charts").evaluate((c) => c.previousElementSibling?.textContent)).toMatch(/Stale: these charts .*z1/);
    expect(await page.inputValue("input[name='z1']")).toBe("4");
    await page.fill("input[name='m']", "");
    await page.locator("input[name='m']").pressSequentially("e");
    await expect.poll(() => page.textContent("#err-m")).toContain("m must be a number from 0.1 mm to 50 mm");
    await page.waitForTimeout(400);
    expect(await shownTexts(page)).toEqual(before);
    expect(page.url()).not.toContain("z1=");
    await page.fill("input[name='z1']", "14");
    await page.fill("input[name='m']", "2.5");
    await expectDesignShown(page, { z1: 14 });
    expect(await page.getAttribute("#results", "data-stale")).toBeNull();
    expect(await page.getAttribute("#charts", "data-stale")).toBeNull();
    expect(await page.locator("#charts").evaluate((c) => (c.previousElementSibling as HTMLElement | null)?.hidden)).toBe(true);
    await page.close();
  });

  test("keyboard only: Tab reaches the first field and arrow keys step it; presets are buttons", async () => {
    const { page } = await open();
    for (let i = 0; i < 40; i++) {
      await page.keyboard.press("Tab");
      if (await page.evaluate(() => document.activeElement?.getAttribute("name") === "z1")) break;
    }
    await page.keyboard.press("ArrowUp");
    await expectDesignShown(page, { z1: 14 });
    await page.focus("button[data-preset='clean']");
    await page.keyboard.press("Enter");
    await expectDesignShown(page, { z1: 13, z2: 13, x1: 0.3, x2: 0.3 });
    expect(await page.locator("[data-level='error']").count()).toBe(0);
    await page.keyboard.press("Tab");
    await page.keyboard.press("Enter");
    await expectDesignShown(page, {});
    await page.close();
  });

  test("copy link: the copied link opened in a fresh page gives the same design", async () => {
    const context = await browser.newContext();
    await context.grantPermissions(["clipboard-read", "clipboard-write"], { origin: new URL(BASE_URL).origin });
    const page = await context.newPage();
    await page.goto(`${BASE_URL}`);
    await page.fill("input[name='x1']", "0.2");
    await page.fill("input[name='b']", "35");
    await page.click("button.copy-link");
    await expect.poll(() => page.textContent(".copy-status")).toMatch(/copied|Ctrl\+C/);
    const copied = await page.evaluate(async () => navigator.clipboard.readText().catch(() => ""))
      || await page.inputValue(".link-field");
    expect(copied).toMatch(/x1=0\.2&b=35$/);
    const fresh = await context.newPage();
    await fresh.goto(copied);
    await fresh.waitForSelector("[data-result='pump.flow']");
    await expectDesignShown(fresh, { x1: 0.2, b: 35 });
    await context.close();
  });
});
