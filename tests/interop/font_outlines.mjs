// Prints the outlines opentype.js reads from a font, as an oracle for
// swept's font reader (tests/io/font_interop_test.cpp):
//
//   node font_outlines.mjs FONT SIZE TEXT...
//
// For each text, a line "text" and the text, a line "glyphs" and the
// glyph indices opentype.js shapes it into (Latin script, kerning and the
// liga feature on), then one path command a line, coordinates in the font's size with y up (opentype.js's y points
// down, so it is negated), numbers in JavaScript's shortest round-trip form:
//   M x y | L x y | Q cx cy x y | C c1x c1y c2x c2y x y | Z
import { readFileSync } from 'node:fs';
import opentype from 'opentype.js';

const [fontFile, sizeText, ...texts] = process.argv.slice(2);
if (fontFile === undefined || sizeText === undefined || texts.length === 0) {
  console.error('usage: node font_outlines.mjs FONT SIZE TEXT...');
  process.exit(2);
}
const bytes = readFileSync(fontFile);
const font = opentype.parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength));
// opentype.js 2.0.0 applies ccmp whatever the options say, and throws on
// DejaVu's chained contextual ccmp lookups (format 2, "not yet
// supported"); ccmp composes marks, which the texts compared do not have,
// so it is switched off by renaming its features.
for (const f of font.tables.gsub?.features ?? []) if (f.tag === 'ccmp') f.tag = 'ccm_';
const size = Number(sizeText);
// HarfBuzz shapes with the script of the text; opentype.js takes the
// font's default (DFLT), where DejaVu Sans has no kerning pairs. The texts
// compared are Latin.
const options = { kerning: true, features: { liga: true }, script: 'latn' };
for (const text of texts) {
  console.log('text', text);
  const glyphs = font.stringToGlyphs(text, options);
  console.log(['glyphs', ...glyphs.map((g) => g.index)].join(' '));
  const up = (y) => (y === 0 ? 0 : -y);
  for (const c of font.getPath(text, 0, 0, size, options).commands) {
    if (c.type === 'M' || c.type === 'L') console.log(c.type, c.x, up(c.y));
    else if (c.type === 'Q') console.log('Q', c.x1, up(c.y1), c.x, up(c.y));
    else if (c.type === 'C') console.log('C', c.x1, up(c.y1), c.x2, up(c.y2), c.x, up(c.y));
    else if (c.type === 'Z') console.log('Z');
  }
}
