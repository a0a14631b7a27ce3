// Each <path> of an SVG file as svgpath (npm svgpath 2.7.0) reads it: made
// absolute, smooth commands expanded, arcs turned into cubics (svgpath's
// a2c: ceil(|Δθ| / 90°) pieces, handles 4/3 tan(δ/4)), then the transforms
// of the path and its enclosing <g>s applied, outermost last. The C++ test
// tests/io/svg_interop_test.cpp compares swept's reading with this one.
//
//   node svg_paths.mjs FILE.svg
//
// prints, for each path in document order, a line "path ID" ("path -"
// without an id), then one line per segment: "M x y", "L x y",
// "Q x1 y1 x y", "C x1 y1 x2 y2 x y" or "Z", numbers in JavaScript's
// shortest round-trip form; "error MESSAGE" where svgpath rejects the data. The files are swept's own test corpus
// (tests/data/svg), so a small tag scanner stands in for an XML parser:
// it reads <g>, </g> and <path> tags with double-quoted attributes.

import { readFileSync } from 'node:fs';
import svgpath from 'svgpath';

const text = readFileSync(process.argv[2], 'utf8');
const attributes = (s) => Object.fromEntries([...s.matchAll(/([\w:-]+)\s*=\s*"([^"]*)"/g)].map((m) => [m[1], m[2]]));

const groups = []; // the transforms of the open <g>s, outermost first
const out = [];
for (const tag of text.matchAll(/<(\/?)([\w:]+)([^>]*?)(\/?)>/g)) {
  const [, closing, name, rest, selfClosing] = tag;
  if (name === 'g') {
    if (closing) groups.pop();
    else if (!selfClosing) groups.push(attributes(rest).transform ?? '');
    continue;
  }
  if (name !== 'path' || closing) continue;
  const a = attributes(rest);
  out.push(`path ${a.id ?? '-'}`);
  // Absolute, with S/T/A expanded; H and V written as L so that every
  // transform applies to a full point.
  const parsed = svgpath(a.d);
  // svgpath keeps what it read before an error; the file is then no test.
  if (parsed.err) out.push(`error ${parsed.err}`);
  const flat = parsed.abs().unshort().unarc();
  let x = 0, y = 0, startX = 0, startY = 0;
  const lines = [];
  for (const s of flat.segments) {
    if (s[0] === 'H') lines.push(['L', s[1], y]);
    else if (s[0] === 'V') lines.push(['L', x, s[1]]);
    else lines.push(s);
    const last = lines[lines.length - 1];
    if (last[0] !== 'Z' && last[0] !== 'z') [x, y] = last.slice(-2);
    if (last[0] === 'M') [startX, startY] = [last[1], last[2]];
    if (last[0] === 'Z' || last[0] === 'z') [x, y] = [startX, startY];
  }
  const transform = [...groups, a.transform ?? ''].join(' ');
  // svgpath applies a transform when the path is next written out (toString).
  const done = svgpath(svgpath(lines.map((s) => s.join(' ')).join(' ')).transform(transform).toString());
  for (const s of done.segments) out.push(s[0] === 'z' ? 'Z' : s.join(' '));
}
console.log(out.join('\n'));
