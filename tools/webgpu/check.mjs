// Checks WGSL files with Tint, Chrome's WGSL compiler, through Dawn's node
// binding (the `webgpu` npm package) and its null back end, which parses and
// resolves shaders without a GPU.
//
//   node tools/webgpu/check.mjs FILE_OR_FOLDER...
//
// Prints one line per refused file (file, line:column, Tint's message) and a
// summary; exits 1 if Tint refuses any file, or if there is none to check.
import { create, globals } from 'webgpu';
import fs from 'node:fs';
import path from 'node:path';

Object.assign(globalThis, globals);

const files = [];
for (const arg of process.argv.slice(2)) {
  if (fs.statSync(arg).isDirectory()) {
    for (const f of fs.readdirSync(arg).sort()) {
      if (f.endsWith('.wgsl')) files.push(path.join(arg, f));
    }
  } else {
    files.push(arg);
  }
}
if (files.length === 0) {
  console.error('tint: no .wgsl files to check');
  process.exit(1);
}

const gpu = create(['backend=null']);
const adapter = await gpu.requestAdapter();
const device = await adapter.requestDevice();
let refused = 0;
for (const f of files) {
  device.pushErrorScope('validation');
  const module = device.createShaderModule({ code: fs.readFileSync(f, 'utf8') });
  const info = await module.getCompilationInfo();
  const scoped = await device.popErrorScope();
  const error = info.messages.find((m) => m.type === 'error');
  if (error || scoped) {
    refused += 1;
    const where = error ? `${error.lineNum}:${error.linePos} ${error.message}` : scoped.message;
    console.log(`${f}: refused: ${where}`);
  }
}
console.log(`tint: ${files.length - refused} of ${files.length} WGSL files accepted`);
process.exit(refused === 0 ? 0 : 1);
