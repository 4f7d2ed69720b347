// Build steps of the extension, run through `npm run ...` (see package.json):
//   assets   copy the generated grammar and the mgfls binary in, draw the icon
//   bundle   bundle src/extension.ts and vscode-languageclient into dist/extension.js (esbuild)
//   package  assets + bundle + `vsce package --target <this platform>`: the .vsix
//   test     type-check, bundle src/test/*.test.ts and run them with node's test runner
// Inputs, all optional: MGF_ROOT (repository root; default ../..), MGF_SERVER (the mgfls binary;
// default $MGF_ROOT/build/release/server/mgfls), MGF_VSIX_OUT (directory of the .vsix; default
// here), MGF_VSCE_TARGET (override the platform target), MGF_TEST_OUT (where tests are bundled).
import { execFileSync, spawnSync } from "node:child_process";
import * as fs from "node:fs";
import * as path from "node:path";
import { fileURLToPath } from "node:url";
import * as zlib from "node:zlib";

const here = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const root = path.resolve(process.env.MGF_ROOT ?? path.join(here, "..", ".."));
const exe = process.platform === "win32" ? "mgfls.exe" : "mgfls";
const server = path.resolve(process.env.MGF_SERVER ?? path.join(root, "build", "release", "server", exe));

function fail(message) {
  console.error(`build: ${message}`);
  process.exit(1);
}

function vsceTarget() {
  if (process.env.MGF_VSCE_TARGET) return process.env.MGF_VSCE_TARGET;
  const arch = { x64: "x64", arm64: "arm64", arm: "armhf" }[process.arch];
  if (!arch) fail(`no VS Code target for the architecture ${process.arch}`);
  if (process.platform === "linux")
    return `${fs.existsSync("/etc/alpine-release") ? "alpine" : "linux"}-${arch}`;
  if (process.platform === "darwin" || process.platform === "win32") return `${process.platform}-${arch}`;
  fail(`no VS Code target for the platform ${process.platform}`);
}

// ---- icon: a lit sphere on a dark tile, drawn here so the repository holds no binary ----------

function crc32(bytes) {
  let c = ~0;
  for (const b of bytes) {
    c ^= b;
    for (let k = 0; k < 8; ++k) c = (c >>> 1) ^ (0xedb88320 & -(c & 1));
  }
  return ~c >>> 0;
}

function pngChunk(type, data) {
  const out = Buffer.alloc(12 + data.length);
  out.writeUInt32BE(data.length, 0);
  out.write(type, 4, "ascii");
  data.copy(out, 8);
  out.writeUInt32BE(crc32(out.subarray(4, 8 + data.length)), 8 + data.length);
  return out;
}

export function drawIcon(size = 128) {
  const rows = [];
  const light = [-0.45, -0.55, 0.7];
  const norm = Math.hypot(...light);
  for (let y = 0; y < size; ++y) {
    const row = Buffer.alloc(1 + size * 4); // filter byte 0, then RGBA
    for (let x = 0; x < size; ++x) {
      const u = (x + 0.5) / size, v = (y + 0.5) / size;
      // Rounded tile: distance outside a square inset by the corner radius.
      const r = 0.16, dx = Math.max(Math.abs(u - 0.5) - (0.5 - r), 0), dy = Math.max(Math.abs(v - 0.5) - (0.5 - r), 0);
      const inside = Math.hypot(dx, dy) <= r;
      let rgb = [30 + 20 * v, 38 + 22 * v, 56 + 30 * v];
      const sx = (u - 0.5) / 0.34, sy = (v - 0.52) / 0.34, s2 = sx * sx + sy * sy;
      if (s2 <= 1) {
        const sz = Math.sqrt(1 - s2);
        const lambert = Math.max(0, (sx * light[0] + sy * light[1] + sz * light[2]) / norm);
        const spec = Math.pow(lambert, 40);
        rgb = [255 * (0.12 + 0.85 * lambert) + 80 * spec, 190 * (0.1 + 0.85 * lambert) + 90 * spec, 70 * (0.1 + 0.8 * lambert) + 120 * spec];
      } else if (sy > 0.75 && Math.abs(sx) < 1.25 && ((sx * sx) / 1.5 + (sy - 1.0) ** 2 * 25) < 1) {
        rgb = rgb.map((c) => c * 0.55); // the sphere's shadow on the floor
      }
      const o = 1 + x * 4;
      row[o] = Math.min(255, Math.round(rgb[0]));
      row[o + 1] = Math.min(255, Math.round(rgb[1]));
      row[o + 2] = Math.min(255, Math.round(rgb[2]));
      row[o + 3] = inside ? 255 : 0;
    }
    rows.push(row);
  }
  const header = Buffer.alloc(13);
  header.writeUInt32BE(size, 0);
  header.writeUInt32BE(size, 4);
  header.set([8, 6, 0, 0, 0], 8); // 8-bit RGBA, no interlace
  return Buffer.concat([
    Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    pngChunk("IHDR", header),
    pngChunk("IDAT", zlib.deflateSync(Buffer.concat(rows), { level: 9 })),
    pngChunk("IEND", Buffer.alloc(0)),
  ]);
}

// ---- steps -------------------------------------------------------------------------------------

function assets() {
  const grammar = path.join(root, "grammar", "mgf.tmLanguage.json");
  if (!fs.existsSync(grammar)) fail(`${grammar} is missing (MGF_ROOT=${root})`);
  fs.mkdirSync(path.join(here, "syntaxes"), { recursive: true });
  fs.copyFileSync(grammar, path.join(here, "syntaxes", "mgf.tmLanguage.json"));

  if (!fs.existsSync(server))
    fail(`the language server ${server} is missing: build it first with ` +
      "`cmake --preset release && cmake --build --preset release --target mgfls` " +
      "in the repository root, or point MGF_SERVER at an mgfls binary");
  fs.mkdirSync(path.join(here, "server"), { recursive: true });
  const bundled = path.join(here, "server", exe);
  fs.copyFileSync(server, bundled);
  fs.chmodSync(bundled, 0o755);

  fs.mkdirSync(path.join(here, "media"), { recursive: true });
  fs.writeFileSync(path.join(here, "media", "icon.png"), drawIcon());
  console.log(`build: grammar from ${grammar}, server from ${server}`);
}

async function esbuild(options) {
  const { build } = await import("esbuild");
  await build({ bundle: true, platform: "node", format: "cjs", target: "node18", logLevel: "warning", ...options });
}

async function bundle() {
  await esbuild({
    entryPoints: [path.join(here, "src", "extension.ts")],
    outfile: path.join(here, "dist", "extension.js"),
    external: ["vscode"],
    minify: true,
  });
}

async function packageVsix() {
  assets();
  await bundle();
  const manifest = JSON.parse(fs.readFileSync(path.join(here, "package.json"), "utf8"));
  const target = vsceTarget();
  const outDir = path.resolve(process.env.MGF_VSIX_OUT ?? here);
  fs.mkdirSync(outDir, { recursive: true });
  const out = path.join(outDir, `${manifest.name}-${manifest.version}-${target}.vsix`);
  const vsce = path.join(here, "node_modules", "@vscode", "vsce", "vsce");
  execFileSync(process.execPath, [vsce, "package", "--no-dependencies", "--allow-missing-repository", "--target", target, "--out", out], {
    cwd: here,
    stdio: ["ignore", "inherit", "inherit"],
  });
  console.log(`build: ${out}`);
}

async function test() {
  // Type-check everything first: esbuild strips types without checking them.
  const tsc = spawnSync(process.execPath, [path.join(here, "node_modules", "typescript", "bin", "tsc"), "-p", here], { stdio: "inherit" });
  if (tsc.status !== 0) fail("type errors (tsc -p editors/vscode)");
  const outDir = path.resolve(process.env.MGF_TEST_OUT ?? path.join(here, "out", "test"));
  const dir = path.join(here, "src", "test");
  const tests = fs.readdirSync(dir).filter((f) => f.endsWith(".test.ts")).sort();
  fs.rmSync(outDir, { recursive: true, force: true });
  await esbuild({ entryPoints: tests.map((f) => path.join(dir, f)), outdir: outDir });
  const files = tests.map((f) => path.join(outDir, f.replace(/\.ts$/, ".js")));
  const run = spawnSync(process.execPath, ["--test", ...files], { stdio: "inherit" });
  process.exit(run.status ?? 1);
}

const steps = { assets, bundle, package: packageVsix, test };
const step = steps[process.argv[2]];
if (!step) fail(`usage: build.mjs ${Object.keys(steps).join("|")}`);
await step();
