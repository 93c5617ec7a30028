// Writes reference conversions by munsell.js itself, for tests/color/munsell_js_reference.csv:
// a deterministic sweep over the whole renotation range (all 40 grid hues and in-between hues,
// hue wrap at 0/100, dark values < 1, values up to 10, chromas up to 60 = extrapolation).
// Usage: node reference.js PACKAGE_DIR > tests/color/munsell_js_reference.csv
'use strict';
const path = require('path');
const m = require(path.resolve(process.argv[2], 'dist/src/index.js'));

// Small deterministic LCG so the sweep needs no dependency and never changes.
let state = 12345;
const rand = () => {
  state = (state * 1103515245 + 12345) % 2147483648;
  return state / 2147483648;
};
const rows = [];
const add = (h, v, c) => {
  const lin = m.mhvcToLinearRgb(h, v, c);
  const lch = m.mhvcToLchab(h, v, c);
  const xyz = m.mhvcToXyz(h, v, c);
  const s8 = m.mhvcToRgb255(h, v, c);
  const f = (x) => String(Number(x.toPrecision(12)));
  rows.push([h, v, c].map(String).concat([...lch, ...xyz, ...lin].map(f), s8.map(String)).join(','));
};
const hues = [0, 2.5, 7.5, 37.5, 97.5, 99.9, 0.1, 62.5, 12.3];
const values = [0, 0.05, 0.1, 0.2, 0.3, 0.5, 0.8, 0.99, 1, 1.5, 2, 3.3, 5, 6.5, 8, 9, 9.5, 9.9, 10];
const chromas = [0, 0.5, 1, 3.7, 8, 12, 20, 33, 51, 60];
for (const h of hues) for (const v of values) for (const c of chromas) add(h, v, c);
for (let i = 0; i < 600; ++i) {
  const h = Math.round(rand() * 1000) / 10;
  const v = Math.round(rand() * 100) / 10;
  const c = Math.round(rand() * 300) / 10;
  add(h, v, c);
}
console.log('# Reference conversions by munsell.js 1.1.6 (tools/munsell/reference.js), illuminant C');
console.log('# -> D65 by Bradford, linear sRGB before gamut mapping, srgb8 clamped.');
console.log('hue100,value,chroma,lstar,cstar,hab,x,y,z,lin_r,lin_g,lin_b,srgb8_r,srgb8_g,srgb8_b');
console.log(rows.join('\n'));
