/**
 * The design in the query string: exactly the inputs that differ from the
 * defaults, params by their schema urlKey, sweep ranges as "fN=from~to".
 * Pure functions (no DOM): decode never throws and falls back key by key.
 */
import { DEFAULT_RANGES, RANGES, RANGE_SEPARATOR, type FigureRanges } from "../charts/ranges.ts";
import { DEFAULTS, PARAMS } from "../model/params.ts";
import { describeGiven } from "../model/validate.ts";
import type { AppState } from "./store.ts";
import { parseParam, parseRange } from "./parse.ts";

/** One query key that was ignored, and why. */
export interface UrlIssue {
  readonly key: string;
  readonly message: string;
}

export interface Decoded {
  readonly state: AppState;
  readonly issues: readonly UrlIssue[];
}

export function defaultState(): AppState {
  return { params: DEFAULTS, ranges: DEFAULT_RANGES };
}

/** Query string (no "?") of the non-default inputs; "" for the defaults. */
export function encode(state: AppState): string {
  const parts: string[] = [];
  for (const spec of PARAMS) {
    const v = state.params[spec.key];
    if (v !== spec.default) parts.push(`${spec.urlKey}=${numberText(v)}`);
  }
  for (const spec of RANGES) {
    const r = state.ranges[spec.figure];
    const d = DEFAULT_RANGES[spec.figure];
    if (r.from !== d.from || r.to !== d.to) {
      parts.push(`${spec.urlKey}=${rangeText(r)}`);
    }
  }
  return parts.join("&");
}

/** Shortest text that parses back to the same double (never "-0"). */
function numberText(v: number): string {
  return String(v === 0 ? 0 : v);
}

/** A sweep range as the URL writes it, "from~to". */
const rangeText = (r: { readonly from: number; readonly to: number }): string => `${numberText(r.from)}${RANGE_SEPARATOR}${numberText(r.to)}`;

const PARAM_BY_URL = new Map(PARAMS.map((s) => [s.urlKey, s]));
const RANGE_BY_URL = new Map(RANGES.map((s) => [s.urlKey, s]));

/**
 * Parses a query string (with or without "?"); every value that is not used as given
 * yields an issue, which says what is used instead: another value of the same key from
 * the link (the last valid one counts) or the default.
 */
export function decode(query: string): Decoded {
  const params: Record<string, number> = { ...DEFAULTS };
  const ranges: Record<string, FigureRanges[keyof FigureRanges]> = { ...DEFAULT_RANGES };
  const entries = [...new URLSearchParams(query.startsWith("?") ? query.slice(1) : query)];
  /** Per key: how often it appears, and the text of its last valid value. */
  const count = new Map<string, number>();
  const usedText = new Map<string, string>();
  const bad: { key: string; message: string }[] = [];
  for (const [key, raw] of entries) {
    count.set(key, (count.get(key) ?? 0) + 1);
    const pSpec = PARAM_BY_URL.get(key);
    const rSpec = RANGE_BY_URL.get(key);
    if (pSpec !== undefined) {
      const r = parseParam(pSpec, raw);
      if (r.ok) { params[pSpec.key] = r.value; usedText.set(key, numberText(r.value)); } else bad.push({ key, message: r.message });
    } else if (rSpec !== undefined) {
      const r = parseRange(rSpec, raw);
      if (r.ok) { ranges[rSpec.figure] = r.value; usedText.set(key, rangeText(r.value)); } else bad.push({ key, message: r.message });
    } else {
      bad.push({ key, message: `unknown parameter ${describeGiven(key)} ignored` });
    }
  }
  const instead = (key: string): string => {
    const given = usedText.get(key);
    if (given !== undefined) return `${key}=${given}, given elsewhere in the link, is used`;
    const p = PARAM_BY_URL.get(key);
    const r = RANGE_BY_URL.get(key);
    const d = p !== undefined ? numberText(p.default) : r !== undefined ? rangeText(r) : "";
    return `the default ${key}=${d} is used`;
  };
  const known = (key: string) => PARAM_BY_URL.has(key) || RANGE_BY_URL.has(key);
  const issues: UrlIssue[] = bad.map(({ key, message }) => ({ key, message: known(key) ? `${message}; ${instead(key)}` : message }));
  for (const [key, n] of count) {
    if (n < 2 || !known(key)) continue;
    const given = usedText.get(key);
    const which = given === undefined ? `none is valid, so ${instead(key)}` : `the last valid one, ${key}=${given}, is used`;
    issues.push({ key, message: `${describeGiven(key)} appears ${n} times; ${which}` });
  }
  // One key's lines together, keys in the order the link first names them (the sort is stable).
  const first = new Map<string, number>();
  entries.forEach(([key], i) => { if (!first.has(key)) first.set(key, i); });
  issues.sort((a, b) => (first.get(a.key) ?? 0) - (first.get(b.key) ?? 0));
  return { state: { params: params as AppState["params"], ranges: ranges as FigureRanges }, issues };
}
