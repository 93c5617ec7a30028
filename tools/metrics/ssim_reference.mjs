// Independent SSIM for the tests of src/image/metrics.cpp: the npm package ssim.js (3.5.0) in
// the configuration of Wang et al. 2004 — their ssim_index.m line by line ('original'), 11x11
// Gaussian window sigma 1.5, K1 = 0.01, K2 = 0.03, L = 255, no downsampling, mean over the
// 'valid' windows — on the integer grey of rgb2grayInteger (exact for grey images R = G = B).
//
//   node tools/metrics/ssim_reference.mjs --modules DIR A.png B.png    -> prints the mean SSIM
//
// DIR holds node_modules/ssim.js (tools/metrics/install-ssim-js.sh DIR). The PNG is decoded here
// with node's zlib (8-bit, non-interlaced, any colour type but palette) so no other package is
// needed.
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { inflateSync } from 'node:zlib';
import path from 'node:path';

function paeth(a, b, c) {
  const p = a + b - c;
  const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

// PNG file -> { width, height, data: RGBA Uint8ClampedArray }.
function decodePng(file) {
  const buf = readFileSync(file);
  const signature = [137, 80, 78, 71, 13, 10, 26, 10];
  if (!signature.every((v, i) => buf[i] === v)) throw new Error(`${file}: not a PNG`);
  let pos = 8, width = 0, height = 0, bitDepth = 0, colorType = 0, interlace = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos);
    const type = buf.toString('latin1', pos + 4, pos + 8);
    const body = buf.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      bitDepth = body[8];
      colorType = body[9];
      interlace = body[12];
    } else if (type === 'IDAT') {
      idat.push(body);
    } else if (type === 'IEND') {
      break;
    }
    pos += 12 + len;
  }
  const channels = { 0: 1, 2: 3, 4: 2, 6: 4 }[colorType];
  if (bitDepth !== 8 || !channels || interlace !== 0)
    throw new Error(`${file}: only 8-bit non-interlaced grey/RGB(A) PNGs are supported`);
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const pixels = new Uint8Array(height * stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let i = 0; i < stride; ++i) {
      const a = i >= channels ? pixels[y * stride + i - channels] : 0;
      const b = y > 0 ? pixels[(y - 1) * stride + i] : 0;
      const c = i >= channels && y > 0 ? pixels[(y - 1) * stride + i - channels] : 0;
      const predictor = [0, a, b, (a + b) >> 1, paeth(a, b, c)][filter];
      if (predictor === undefined) throw new Error(`${file}: bad PNG filter ${filter}`);
      pixels[y * stride + i] = (line[i] + predictor) & 255;
    }
  }
  const data = new Uint8ClampedArray(width * height * 4);
  for (let p = 0; p < width * height; ++p) {
    const s = pixels.subarray(p * channels, (p + 1) * channels);
    const grey = channels < 3;
    data[4 * p] = s[0];
    data[4 * p + 1] = grey ? s[0] : s[1];
    data[4 * p + 2] = grey ? s[0] : s[2];
    data[4 * p + 3] = channels === 2 ? s[1] : channels === 4 ? s[3] : 255;
  }
  return { width, height, data };
}

const args = process.argv.slice(2);
const m = args.indexOf('--modules');
if (m < 0 || args.length !== 4) {
  console.error('usage: node ssim_reference.mjs --modules DIR A.png B.png');
  process.exit(2);
}
const modules = args[m + 1];
const files = args.filter((_, i) => i !== m && i !== m + 1);
const require = createRequire(path.join(path.resolve(modules), 'package.json'));
const { ssim } = require('ssim.js');
const options = {
  ssim: 'original',
  windowSize: 11,
  k1: 0.01,
  k2: 0.03,
  bitDepth: 8,
  downsample: false,
  rgb2grayVersion: 'integer',
};
const { mssim } = ssim(decodePng(files[0]), decodePng(files[1]), options);
console.log(mssim.toFixed(9));
