import fc from "fast-check";
import { describe, expect, test } from "vitest";
import { RANGES } from "../../src/charts/ranges.ts";
import { DEFAULTS, PARAMS, type ParamSpec } from "../../src/model/params.ts";
import { validateParams } from "../../src/model/validate.ts";
import type { AppState } from "../../src/state/store.ts";
import { decode, defaultState, encode } from "../../src/state/url.ts";

/** A valid value of one schema entry (no −0: the URL has one zero). */
const valueOf = (spec: Pick<ParamSpec, "min" | "max" | "integer">): fc.Arbitrary<number> =>
  (spec.integer ? fc.integer({ min: spec.min, max: spec.max })
    : fc.double({ min: spec.min, max: spec.max, noNaN: true, noDefaultInfinity: true })).map((v) => (v === 0 ? 0 : v));

const paramsArb = fc.record(Object.fromEntries(PARAMS.map((s) => [s.key, fc.oneof(fc.constant(s.default), valueOf(s))])));
const rangeArb = (spec: (typeof RANGES)[number]) =>
  fc.oneof(fc.constant({ from: spec.from, to: spec.to }),
    fc.tuple(valueOf(spec), valueOf(spec)).filter(([a, b]) => a !== b)
      .map(([a, b]) => ({ from: Math.min(a, b), to: Math.max(a, b) })));
const rangesArb = fc.record(Object.fromEntries(RANGES.map((r) => [r.figure, rangeArb(r)])));
const stateArb = fc.record({ params: paramsArb, ranges: rangesArb }) as fc.Arbitrary<AppState>;

function expectValid(state: AppState): void {
  expect(validateParams(state.params).ok).toBe(true);
  for (const spec of RANGES) {
    const r = state.ranges[spec.figure];
    expect(r.from).toBeLessThan(r.to);
    expect(r.from).toBeGreaterThanOrEqual(spec.min);
    expect(r.to).toBeLessThanOrEqual(spec.max);
  }
}

describe("state/url", () => {
  test("encode() of the defaults is the empty string", () => {
    expect(encode(defaultState())).toBe("");
  });

  test("encode() writes only the keys that differ from the defaults", () => {
    const s = defaultState();
    expect(encode({ ...s, params: { ...DEFAULTS, z1: 15, x1: 0.3 } })).toBe("z1=15&x1=0.3");
    expect(encode({ ...s, ranges: { ...s.ranges, "3": { from: 8, to: 30 } } })).toBe("f3=8~30");
  });

  test("decode(encode(s)) returns s with no issues for random valid states", () => {
    fc.assert(fc.property(stateArb, (s) => {
      const d = decode(encode(s));
      expect(d.issues).toEqual([]);
      expect(d.state).toEqual(s);
    }), { numRuns: 300 });
  });

  test("decode() accepts a leading '?' and percent-encoded values", () => {
    const d = decode("?z1=15&x1=%2D0.2&f8=15%7E30");
    expect(d.issues).toEqual([]);
    expect(d.state.params).toEqual({ ...DEFAULTS, z1: 15, x1: -0.2 });
    expect(d.state.ranges["8"]).toEqual({ from: 15, to: 30 });
  });

  test("decode() of any string yields a valid state and never throws", () => {
    const anyQuery = fc.oneof(fc.string(), fc.webSegment(), fc.webQueryParameters(),
      fc.array(fc.tuple(fc.constantFrom(...PARAMS.map((p) => p.urlKey), ...RANGES.map((r) => r.urlKey), "zz"), fc.string()))
        .map((kv) => kv.map(([k, v]) => `${k}=${encodeURIComponent(v)}`).join("&")));
    fc.assert(fc.property(anyQuery, (q) => {
      const d = decode(q);
      expectValid(d.state);
      // Each issue ends by saying what happens instead: a value used, or the key ignored.
      for (const i of d.issues) expect(i.message).toMatch(/(is used|ignored)$/);
    }), { numRuns: 500 });
  });

  test("decode() falls back field by field and names every ignored key", () => {
    const d = decode("?z1=abc&m=-5&alpha=%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E&zz=1&z2=20&f3=40~6");
    expect(d.issues.map((i) => i.key)).toEqual(["z1", "m", "alpha", "zz", "f3"]);
    expect(d.state.params).toEqual({ ...DEFAULTS, z2: 20 });
    expect(d.issues[0]?.message).toContain("z1 must be an integer from 5 to 200");
    expect(d.issues[1]?.message).toContain("m must be a number from 0.1 mm to 50 mm; got -5");
    expect(d.issues[3]?.message).toContain("unknown parameter \"zz\"");
  });

  test("decode() rejects non-decimal spellings and non-integer teeth", () => {
    for (const q of ["z1=0x10", "z1=13.5", "m=Infinity", "m=", "m=1e400", "n=NaN", "b= "]) {
      const d = decode(q);
      expect(d.issues, q).toHaveLength(1);
      expect(d.state).toEqual(defaultState());
    }
  });

  test("decode() reports a repeated key, and says which of its values is used", () => {
    const d = decode("z1=14&z1=15");
    expect(d.state.params.z1).toBe(15);
    expect(d.issues).toEqual([{ key: "z1", message: '"z1" appears 2 times; the last valid one, z1=15, is used' }]);
  });

  test("decode() says what is used instead of a bad value: another value of the key from the link, or the default", () => {
    // Found in exploratory testing: the notice said "default used" while z1 = 20 from the link was used.
    const d = decode("z1=20&z1=abc");
    expect(d.state.params.z1).toBe(20);
    expect(d.issues.map((i) => i.message)).toEqual([
      'z1 must be an integer from 5 to 200; got "abc"; z1=20, given elsewhere in the link, is used',
      '"z1" appears 2 times; the last valid one, z1=20, is used',
    ]);
    expect(decode("f3=40~6").issues[0]?.message).toMatch(/; the default f3=6~40 is used$/);
    // One key's lines stand together, in the order the link names the keys.
    expect(decode("z1=abc&m=-5&z1=20").issues.map((i) => i.key)).toEqual(["z1", "z1", "m"]);
    expect(decode("z1=abc&z1=").issues.at(-1)?.message).toBe('"z1" appears 2 times; none is valid, so the default z1=13 is used');
    // A decimal beyond a double is reported as written.
    expect(decode("m=1e400").issues[0]?.message).toBe('m must be a number from 0.1 mm to 50 mm; got "1e400"; the default m=2.5 is used');
    expect(decode("m=1e-400").issues[0]?.message).toBe('m must be a number from 0.1 mm to 50 mm; got "1e-400"; the default m=2.5 is used');
    expect(decode("m=0").issues[0]?.message).toBe("m must be a number from 0.1 mm to 50 mm; got 0; the default m=2.5 is used");
  });
});
