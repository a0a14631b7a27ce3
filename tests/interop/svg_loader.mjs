// Each drawn element of an SVG file as three.js's SVGLoader (npm three
// 0.188.0, examples/jsm/loaders/SVGLoader.js) reads it, with the DOM of npm
// @xmldom/xmldom 0.9.12 standing in for the browser's. The C++ test
// tests/io/svg_loader_interop_test.cpp compares swept's reading with this one.
//
//   node svg_loader.mjs FILE.svg
//
// prints, for each ShapePath that SVGLoader.parse returns (document order),
//   path ID FILL-RULE ELEMENT      (ID "-" without one; ELEMENT: path, rect, ...)
//   matrix a b c d e f             its transform, SVG's matrix(a b c d e f)
// then for each of its subpaths (three's Path) "subpath AUTOCLOSE" (0 or 1)
// and one line per curve, after SVGLoader has transformed it:
//   L x1 y1 x2 y2                  LineCurve
//   Q x0 y0 x1 y1 x2 y2            QuadraticBezierCurve
//   C x0 y0 x1 y1 x2 y2 x3 y3      CubicBezierCurve
//   E aX aY xRadius yRadius aRotation aStartAngle delta QUIRK
//     EllipseCurve: getPoint(t) is the point at angle aStartAngle + t·delta
//     of the ellipse of centre (aX, aY), those radii, turned by aRotation;
//     delta is the signed sweep getPoint works out from aStartAngle,
//     aEndAngle and aClockwise. QUIRK is "-", or the name of the step of
//     SVGLoader's transformPath that does not give the image of the arc:
//       noskew-nonuniform  transfEllipseNoSkew (a matrix without skew)
//                          scales xRadius and yRadius by the matrix's
//                          column lengths and adds its rotation: the image
//                          only when both scales are equal or the ellipse
//                          is a circle or not turned, else another ellipse;
//       skew-angles-kept   transfEllipseGeneric (a skewing matrix) finds
//                          the image ellipse but keeps the angles of an
//                          arc with (aEndAngle - aStartAngle) % 2π < ε,
//                          taken for a whole ellipse (a whole one, and,
//                          as JavaScript's % keeps the sign, every arc
//                          whose angles decrease): the ellipse is right,
//                          getPoint(t) is not the image of the arc's.
//   S x y ... (25 pairs)           getPoint(j / 24), j = 0..24, of that curve
//   U aX aY xRadius yRadius aRotation aStartAngle delta
//   V x y ... (25 pairs)           the same arc before the transform (from
//                                  the file read without its transform
//                                  attributes), in the element's user space
// Numbers are in JavaScript's shortest round-trip form.

import { readFileSync } from 'node:fs';
import { DOMParser as XmlDomParser } from '@xmldom/xmldom';
import { SVGLoader } from 'three/examples/jsm/loaders/SVGLoader.js';

// What SVGLoader asks of a browser's DOM that xmldom lacks: querySelectorAll
// (of tag names only: SVGLoader asks for <style>, gradients and <stop>s),
// an element's viewportElement (for <use>: where getElementById is) and its
// style (the style attribute's declarations, "" for a property not set).
function querySelectorAll(selectors) {
  return selectors.split(',').flatMap((tag) => [...this.getElementsByTagName(tag.trim())]);
}
class DOMParser {
  parseFromString(text, type) {
    const doc = new XmlDomParser().parseFromString(text, type);
    const documentProto = Object.getPrototypeOf(doc);
    const elementProto = Object.getPrototypeOf(doc.documentElement);
    if (!documentProto.querySelectorAll) documentProto.querySelectorAll = querySelectorAll;
    if (!elementProto.querySelectorAll) elementProto.querySelectorAll = querySelectorAll;
    if (!Object.getOwnPropertyDescriptor(elementProto, 'viewportElement')) {
      Object.defineProperty(elementProto, 'viewportElement', {
        get() {
          return this.ownerDocument;
        },
      });
      Object.defineProperty(elementProto, 'style', {
        get() {
          const declarations = {};
          for (const d of (this.getAttribute('style') || '').split(';')) {
            const colon = d.indexOf(':');
            if (colon > 0) declarations[d.slice(0, colon).trim()] = d.slice(colon + 1).trim();
          }
          return new Proxy(declarations, { get: (target, name) => target[name] ?? '' });
        },
      });
    }
    return doc;
  }
}
globalThis.DOMParser = DOMParser;

// EllipseCurve.getPoint's signed sweep (three 0.188.0, EllipseCurve.js).
function sweep(curve) {
  const twoPi = Math.PI * 2;
  let delta = curve.aEndAngle - curve.aStartAngle;
  const samePoints = Math.abs(delta) < Number.EPSILON;
  while (delta < 0) delta += twoPi;
  while (delta > twoPi) delta -= twoPi;
  if (delta < Number.EPSILON) delta = samePoints ? 0 : twoPi;
  if (curve.aClockwise === true && !samePoints) delta = delta === twoPi ? -twoPi : delta - twoPi;
  return delta;
}

// Which step of transformPath (SVGLoader.js) misreads this arc under the
// matrix m (three's Matrix3, column-major), if any.
function quirk(before, m) {
  const e = m.elements;
  const sx = Math.hypot(e[0], e[1]);
  const sy = Math.hypot(e[3], e[4]);
  const basisDot = e[0] * e[3] + e[1] * e[4];
  const skewed = basisDot !== 0 && Math.abs(basisDot / (sx * sy)) > Number.EPSILON;
  if (skewed) return (before.aEndAngle - before.aStartAngle) % (2 * Math.PI) < Number.EPSILON ? 'skew-angles-kept' : '-';
  const uniform = Math.abs(sx - sy) <= 1e-12 * Math.max(sx, sy);
  const circle = before.xRadius === before.yRadius;
  return uniform || circle || before.aRotation % (Math.PI / 2) === 0 ? '-' : 'noskew-nonuniform';
}

const samples = (curve) =>
  Array.from({ length: 25 }, (_, j) => {
    const p = curve.getPoint(j / 24);
    return `${p.x} ${p.y}`;
  }).join(' ');
const ellipse = (c) => `${c.aX} ${c.aY} ${c.xRadius} ${c.yRadius} ${c.aRotation} ${c.aStartAngle} ${sweep(c)}`;

const text = readFileSync(process.argv[2], 'utf8');
const loader = new SVGLoader();
const read = loader.parse(text).paths;
// The same elements in their own user spaces: every transform attribute gone.
const untransformed = loader.parse(text.replace(/\stransform\s*=\s*"[^"]*"/g, '')).paths;
if (untransformed.length !== read.length) throw new Error('the file without transforms draws other paths');

const out = [];
read.forEach((shapePath, i) => {
  const { node, style, transform } = shapePath.userData;
  const e = transform.elements;
  out.push(`path ${node.getAttribute('id') || '-'} ${style.fillRule ?? 'nonzero'} ${node.nodeName}`);
  out.push(`matrix ${e[0]} ${e[1]} ${e[3]} ${e[4]} ${e[6]} ${e[7]}`);
  shapePath.subPaths.forEach((subPath, s) => {
    out.push(`subpath ${subPath.autoClose ? 1 : 0}`);
    subPath.curves.forEach((c, k) => {
      if (c.isLineCurve) out.push(`L ${c.v1.x} ${c.v1.y} ${c.v2.x} ${c.v2.y}`);
      else if (c.isQuadraticBezierCurve) out.push(`Q ${c.v0.x} ${c.v0.y} ${c.v1.x} ${c.v1.y} ${c.v2.x} ${c.v2.y}`);
      else if (c.isCubicBezierCurve)
        out.push(`C ${c.v0.x} ${c.v0.y} ${c.v1.x} ${c.v1.y} ${c.v2.x} ${c.v2.y} ${c.v3.x} ${c.v3.y}`);
      else if (c.isEllipseCurve) {
        const before = untransformed[i].subPaths[s].curves[k];
        out.push(`E ${ellipse(c)} ${quirk(before, transform)}`);
        out.push(`S ${samples(c)}`);
        out.push(`U ${ellipse(before)}`);
        out.push(`V ${samples(before)}`);
      } else throw new Error(`a curve of an unknown kind: ${c.type}`);
    });
  });
});
console.log(out.join('\n'));
