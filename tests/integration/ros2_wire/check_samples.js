// Decodes every <pkg>_<Name>.cdr written by kestrel-test-ros2-samples with Foxglove's ROS 2
// CDR reader and ROS 2 Jazzy's message definitions (@foxglove/rosmsg-msgs-common), and checks
// that every field equals what the generated C++ code held, that Foxglove's writer produces the
// same bytes, and that the DDS type name is ROS 2's ("sensor_msgs::msg::dds_::Image_").
// Usage: node check_samples.js SAMPLES_DIR NODE_MODULES_DIR
'use strict';
const fs = require('fs');
const path = require('path');

const [dir, modules] = process.argv.slice(2);
if (!dir || !modules) {
  console.error('usage: node check_samples.js SAMPLES_DIR NODE_MODULES_DIR');
  process.exit(2);
}
let common, ser;
try {
  common = require(path.resolve(modules, '@foxglove/rosmsg-msgs-common'));
  ser = require(path.resolve(modules, '@foxglove/rosmsg2-serialization'));
} catch (e) {
  console.error(`cannot load the Foxglove packages from ${modules}: run "npm ci --prefix tests/js" (tools/setup does)`);
  process.exit(2);
}
const defs = common.ros2jazzy;

// Foxglove's definitions name types "pkg/Name"; ours are "pkg/msg/Name".
function definitionsFor(rosType) {
  const short = rosType.replace('/msg/', '/');
  const out = [];
  const seen = new Set();
  (function add(name) {
    if (seen.has(name)) return;
    seen.add(name);
    const d = defs[name];
    if (!d) throw new Error(`ROS 2 Jazzy has no definition of ${name}`);
    out.push(d);
    for (const f of d.definitions) if (f.isComplex) add(f.type);
  })(short);
  return out;
}

function normalise(v) {
  if (ArrayBuffer.isView(v)) return Array.from(v);
  if (Array.isArray(v)) return v.map(normalise);
  if (v !== null && typeof v === 'object') {
    const o = {};
    for (const k of Object.keys(v)) o[k] = normalise(v[k]);
    return o;
  }
  if (typeof v === 'bigint') return Number(v);
  return v;
}

function compare(expected, actual, where, errors) {
  if (Array.isArray(expected)) {
    if (!Array.isArray(actual) || actual.length !== expected.length) {
      errors.push(`${where}: expected ${expected.length} elements, got ${JSON.stringify(actual)}`);
      return;
    }
    expected.forEach((e, i) => compare(e, actual[i], `${where}[${i}]`, errors));
  } else if (expected !== null && typeof expected === 'object') {
    const keys = new Set([...Object.keys(expected), ...Object.keys(actual || {})]);
    for (const k of keys) {
      if (!(k in expected)) errors.push(`${where}.${k}: decoded but not in the C++ sample`);
      else if (!actual || !(k in actual)) errors.push(`${where}.${k}: missing in the decoded message`);
      else compare(expected[k], actual[k], `${where}.${k}`, errors);
    }
  } else if (expected !== actual) {
    errors.push(`${where}: expected ${JSON.stringify(expected)}, got ${JSON.stringify(actual)}`);
  }
}

const files = fs.readdirSync(dir).filter((f) => f.endsWith('.json')).sort();
if (files.length === 0) {
  console.error(`no samples in ${dir}`);
  process.exit(1);
}
let failures = 0;
for (const f of files) {
  const meta = JSON.parse(fs.readFileSync(path.join(dir, f), 'utf8'));
  const cdr = fs.readFileSync(path.join(dir, f.replace('.json', '.cdr')));
  const errors = [];
  const [pkg, , name] = meta.ros_type.split('/');
  const wantName = `${pkg}::msg::dds_::${name}_`;
  if (meta.dds_type_name !== wantName) errors.push(`DDS type name ${meta.dds_type_name}, ROS 2 uses ${wantName}`);
  const d = definitionsFor(meta.ros_type);
  const decoded = normalise(new ser.MessageReader(d).readMessage(cdr));
  compare(meta.value, decoded, meta.ros_type, errors);
  const rewritten = Buffer.from(new ser.MessageWriter(d).writeMessage(meta.value));
  if (!rewritten.equals(cdr)) {
    errors.push(`Foxglove writes ${rewritten.length} bytes that differ from the generated code's ${cdr.length}`);
  }
  if (errors.length) {
    failures++;
    console.log(`FAIL ${meta.ros_type}`);
    for (const e of errors) console.log(`  ${e}`);
  } else {
    console.log(`ok   ${meta.ros_type} (${cdr.length} bytes, ${meta.dds_type_name})`);
  }
}
console.log(`${files.length - failures} of ${files.length} types match ROS 2 Jazzy on the wire`);
process.exit(failures ? 1 : 0);
