// Runs compute kernels and scene shaders on Dawn (Chrome's WebGPU, which
// compiles WGSL with Tint) through the `webgpu` npm package, for
// `cargo run -p lighting-examples --example second_implementation`.
//
//   node tools/webgpu/run.mjs JOBS_DIR
//
// JOBS_DIR/manifest.json lists the jobs the example wrote; each job's
// shader is JOBS_DIR/<id>.wgsl and its input words JOBS_DIR/<id>.<name>.bin
// (little-endian). Results go to JOBS_DIR/<id>.out.bin (kernels: the output
// words; scenes: the linear RGBA32F texels, then the sRGB RGBA8 texels), and
// JOBS_DIR/result.json names the adapter and each job's error, if any.
// Exits 2 when Dawn offers no adapter.
import { create, globals } from 'webgpu';
import fs from 'node:fs';
import path from 'node:path';

Object.assign(globalThis, globals);
const dir = process.argv[2];
const manifest = JSON.parse(fs.readFileSync(path.join(dir, 'manifest.json'), 'utf8'));
const gpu = create(['backend=vulkan']);
const adapter = await gpu.requestAdapter();
if (!adapter) {
  console.error('dawn: no Vulkan adapter (Dawn needs a Vulkan driver with dynamic indexing of uniform arrays: Mesa 23 or later)');
  process.exit(2);
}
const info = adapter.info;
const device = await adapter.requestDevice({
  requiredLimits: {
    maxStorageBufferBindingSize: adapter.limits.maxStorageBufferBindingSize,
    maxBufferSize: adapter.limits.maxBufferSize,
  },
});

const read = (job, name) => {
  const b = fs.readFileSync(path.join(dir, `${job.id}.${name}.bin`));
  return new Uint8Array(b.buffer, b.byteOffset, b.byteLength);
};
const upload = (bytes, usage) => {
  const size = Math.max(4, Math.ceil(bytes.byteLength / 4) * 4);
  const buffer = device.createBuffer({ size, usage: usage | GPUBufferUsage.COPY_DST });
  if (bytes.byteLength > 0) {
    const padded = new Uint8Array(size);
    padded.set(bytes);
    device.queue.writeBuffer(buffer, 0, padded);
  }
  return buffer;
};
const readBack = async (encoder, source, size) => {
  const rb = device.createBuffer({ size, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
  encoder.copyBufferToBuffer(source, 0, rb, 0, size);
  device.queue.submit([encoder.finish()]);
  await rb.mapAsync(GPUMapMode.READ);
  return new Uint8Array(rb.getMappedRange().slice(0));
};
const shaderModule = async (job) => {
  const code = fs.readFileSync(path.join(dir, `${job.id}.wgsl`), 'utf8');
  const module = device.createShaderModule({ code });
  const errors = (await module.getCompilationInfo()).messages.filter((m) => m.type === 'error');
  if (errors.length > 0) {
    throw new Error(`Tint refused the shader: ${errors[0].lineNum}:${errors[0].linePos} ${errors[0].message}`);
  }
  return module;
};

async function kernel(job) {
  const module = await shaderModule(job);
  const pipeline = device.createComputePipeline({ layout: 'auto', compute: { module, entryPoint: job.entry } });
  const input = upload(read(job, 'in'), GPUBufferUsage.STORAGE);
  const outBytes = Math.max(4, job.items * job.words_out * 4);
  const output = device.createBuffer({ size: outBytes, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC });
  const count = upload(new Uint8Array(new Uint32Array([job.items, 0, 0, 0]).buffer), GPUBufferUsage.UNIFORM);
  const group = device.createBindGroup({
    layout: pipeline.getBindGroupLayout(0),
    entries: [input, output, count].map((buffer, binding) => ({ binding, resource: { buffer } })),
  });
  const encoder = device.createCommandEncoder();
  const pass = encoder.beginComputePass();
  pass.setPipeline(pipeline);
  pass.setBindGroup(0, group);
  pass.dispatchWorkgroups(Math.ceil(job.items / 64));
  pass.end();
  return readBack(encoder, output, outBytes);
}

async function scene(job) {
  const module = await shaderModule(job);
  const formats = ['rgba32float', 'rgba8unorm-srgb'];
  const pipeline = device.createRenderPipeline({
    layout: 'auto',
    vertex: { module, entryPoint: 'entry_vs' },
    fragment: { module, entryPoint: 'entry_fs', targets: formats.map((format) => ({ format })) },
    primitive: { topology: 'triangle-list' },
  });
  const usage = { gbuffer: GPUBufferUsage.STORAGE, lights: GPUBufferUsage.STORAGE, frame: GPUBufferUsage.UNIFORM, codes: GPUBufferUsage.STORAGE };
  const names = ['gbuffer', 'lights', 'frame', 'codes'];
  const entries = job.bindings.map((binding) => ({
    binding,
    resource: { buffer: upload(read(job, names[binding]), usage[names[binding]]) },
  }));
  const group = device.createBindGroup({ layout: pipeline.getBindGroupLayout(0), entries });
  const targets = formats.map((format) =>
    device.createTexture({ size: [job.width, job.height], format, usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC }));
  const encoder = device.createCommandEncoder();
  const pass = encoder.beginRenderPass({
    colorAttachments: targets.map((t) => ({ view: t.createView(), loadOp: 'clear', storeOp: 'store', clearValue: [0, 0, 0, 1] })),
  });
  pass.setPipeline(pipeline);
  pass.setBindGroup(0, group);
  pass.draw(3);
  pass.end();
  // Rows padded to 256 bytes for the copy, unpadded here.
  const texel = [16, 4];
  const rows = texel.map((t) => Math.ceil((job.width * t) / 256) * 256);
  const buffers = rows.map((row) => device.createBuffer({ size: row * job.height, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST }));
  targets.forEach((texture, k) =>
    encoder.copyTextureToBuffer({ texture }, { buffer: buffers[k], bytesPerRow: rows[k], rowsPerImage: job.height }, [job.width, job.height]));
  device.queue.submit([encoder.finish()]);
  const parts = [];
  for (let k = 0; k < 2; k++) {
    await buffers[k].mapAsync(GPUMapMode.READ);
    const bytes = new Uint8Array(buffers[k].getMappedRange());
    for (let y = 0; y < job.height; y++) {
      parts.push(bytes.slice(y * rows[k], y * rows[k] + job.width * texel[k]));
    }
  }
  return Buffer.concat(parts);
}

const results = [];
for (const job of manifest.jobs) {
  device.pushErrorScope('validation');
  let error = null;
  let out = null;
  try {
    out = job.kind === 'scene' ? await scene(job) : await kernel(job);
  } catch (e) {
    error = String(e.message || e);
  }
  const scoped = await device.popErrorScope();
  if (scoped && !error) error = scoped.message;
  // Only a job that raised no error has a result: a failed one leaves none.
  if (!error) fs.writeFileSync(path.join(dir, `${job.id}.out.bin`), out);
  results.push({ id: job.id, error });
  if (error) console.error(`dawn: job ${job.id} (${job.name}): ${error}`);
}
fs.writeFileSync(path.join(dir, 'result.json'), JSON.stringify({
  adapter: `${info.description || info.device} (Dawn, ${info.vendor}, ${info.architecture})`,
  results,
}, null, 1));
process.exit(0);
