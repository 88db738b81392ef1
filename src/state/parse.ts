/** Strict parsing of one query value against its schema entry (never throws). */
import { RANGE_SEPARATOR, validateRange, type RangeSpec, type SweepRange } from "../charts/ranges.ts";
import type { ParamSpec } from "../model/params.ts";
import { checkValue, describeGiven } from "../model/validate.ts";

export type Parsed<T> = { readonly ok: true; readonly value: T } | { readonly ok: false; readonly message: string };

/** Plain decimal notation only: no hex, no "Infinity", no empty string. */
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

/** The number in `text`, or undefined when it is not a plain decimal. */
export function parseNumber(text: string): number | undefined {
  const t = text.trim();
  if (!DECIMAL.test(t)) return undefined;
  const v = Number(t);
  return v === 0 ? 0 : v;
}

export function parseParam(spec: ParamSpec, raw: string): Parsed<number> {
  const v = parseNumber(raw);
  // A decimal beyond a double (1e400, 1e-400) is reported as written, not as Infinity or 0.
  const underflow = v === 0 && /[1-9]/.test(raw.trim().split(/[eE]/)[0] ?? "");
  const issue = checkValue(spec, v === undefined || !Number.isFinite(v) ? raw : v);
  if (issue === null) return { ok: true, value: v as number };
  return { ok: false, message: underflow ? issue.message.replace(/got [^;]*$/, `got ${describeGiven(raw)}`) : issue.message };
}

/** "from~to", each a plain decimal, valid by the same rule as the chart's range fields. */
export function parseRange(spec: RangeSpec, raw: string): Parsed<SweepRange> {
  const parts = raw.split(RANGE_SEPARATOR);
  const from = parts.length === 2 ? parseNumber(parts[0] ?? "") : undefined;
  const to = parts.length === 2 ? parseNumber(parts[1] ?? "") : undefined;
  if (from !== undefined && to !== undefined) {
    const issues = validateRange(spec.figure, from, to);
    if (issues.from === null && issues.to === null) return { ok: true, value: { from, to } };
  }
  const kind = spec.integer ? "integers" : "numbers";
  const unit = spec.unit === "" ? "" : ` ${spec.unit}`;
  return {
    ok: false,
    message: `${spec.urlKey} must be "from${RANGE_SEPARATOR}to" with from < to, ${kind} from ${spec.min}${unit} to ${spec.max}${unit}; got ${describeGiven(raw)}`,
  };
}
