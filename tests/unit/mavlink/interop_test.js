#!/usr/bin/env node
// Independent check of kestrel_mavlink against node-mavlink 2.3.0 and the MAVLink definitions in
// mavlink-mappings (both pinned in tests/js/package.json), for every message the project uses:
//   1. C++ -> node: kestrel_mavlink_interop writes frames; node-mavlink splits them (CRC checked
//      with its own CRC_EXTRA table) and decodes them; every field is compared with the value
//      C++ encoded. The C++ message table (id, CRC_EXTRA, lengths) is compared with mavlink-mappings.
//   2. Constants: every constant in a "MAVLink enum X" block of enums.hpp / autopilot_modes.hpp
//      is compared with enum X in mavlink-mappings.
//   3. node -> C++: node-mavlink encodes frames (v2, v1, one signed, all-zero payloads); the tool
//      decodes them and compares every field.
// Run by ctest (KESTREL_SOURCE_DIR and KESTREL_BIN_DIR set); exits non-zero on any mismatch.
'use strict';

const fs = require('fs');
const os = require('os');
const path = require('path');
const { execFileSync } = require('child_process');

function fail(message) {
  console.error(`mavlink_node_interop: FAIL: ${message}`);
  process.exit(1);
}

const sourceDir = process.env.KESTREL_SOURCE_DIR;
const binDir = process.env.KESTREL_BIN_DIR;
if (!sourceDir || !binDir) fail('KESTREL_SOURCE_DIR and KESTREL_BIN_DIR must be set (run it through ctest)');
const modules = path.join(sourceDir, 'tests', 'js', 'node_modules');
if (!fs.existsSync(path.join(modules, 'node-mavlink', 'package.json'))) {
  fail(`node-mavlink is not installed in ${modules}: run \`npm ci --prefix tests/js\` (tools/setup runs it)`);
}
const tool = path.join(binDir, 'kestrel_mavlink_interop');
if (!fs.existsSync(tool)) fail(`${tool} not found: build the target kestrel_mavlink_interop`);

const mav = require(path.join(modules, 'node-mavlink'));
const REGISTRY = { ...mav.minimal.REGISTRY, ...mav.common.REGISTRY };
const errors = [];
const error = (m) => errors.push(m);

// ---------------------------------------------------------------------------------------------
// 1. C++ -> node
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'kestrel-mavlink-interop-'));
execFileSync(tool, ['write', dir], { stdio: 'inherit' });
const cppFrames = fs.readFileSync(path.join(dir, 'cpp_frames.bin'));
const cpp = JSON.parse(fs.readFileSync(path.join(dir, 'cpp_expected.json'), 'utf8'));

for (const m of cpp.messages) {
  const clazz = REGISTRY[m.id];
  if (!clazz) {
    error(`message ${m.name} (${m.id}) is not in mavlink-mappings`);
    continue;
  }
  const base = clazz.FIELDS.filter((f) => !f.extension).reduce((n, f) => n + f.size * Math.max(1, f.length), 0);
  if (clazz.MSG_NAME !== m.name) error(`id ${m.id}: C++ calls it ${m.name}, mavlink-mappings ${clazz.MSG_NAME}`);
  if (clazz.MAGIC_NUMBER !== m.crc_extra) error(`${m.name}: CRC_EXTRA C++ ${m.crc_extra}, mavlink-mappings ${clazz.MAGIC_NUMBER}`);
  if (mav.MSG_ID_MAGIC_NUMBER[m.id] !== m.crc_extra) error(`${m.name}: CRC_EXTRA differs from node-mavlink's table`);
  if (clazz.PAYLOAD_LENGTH !== m.length) error(`${m.name}: length C++ ${m.length}, mavlink-mappings ${clazz.PAYLOAD_LENGTH}`);
  if (base !== m.base_length) error(`${m.name}: base length C++ ${m.base_length}, mavlink-mappings ${base}`);
}

function sameValue(type, expected, actual) {
  if (type === 'float') return expected === 'NaN' ? Number.isNaN(actual) : Math.fround(expected) === actual;
  if (type === 'double') return expected === 'NaN' ? Number.isNaN(actual) : expected === actual;
  if (type === 'int64_t' || type === 'uint64_t') return BigInt(expected) === actual;
  return expected === actual;
}

function compareFields(where, clazz, expectedFields, decoded) {
  const names = new Set(clazz.FIELDS.map((f) => f.source));
  for (const name of Object.keys(expectedFields)) {
    if (!names.has(name)) error(`${where}: C++ has a field ${name} that ${clazz.MSG_NAME} does not define`);
  }
  let compared = 0;
  for (const field of clazz.FIELDS) {
    const expected = expectedFields[field.source];
    if (expected === undefined) {
      error(`${where}: C++ lacks field ${field.source}`);
      continue;
    }
    const actual = decoded[field.name];
    const base = field.type.replace('[]', '');
    let ok;
    if (field.type === 'char[]') ok = expected === actual;
    else if (field.type.endsWith('[]')) {
      ok = Array.isArray(expected) && expected.length === actual.length &&
           expected.every((e, i) => sameValue(base, e, actual[i]));
    } else ok = sameValue(field.type === 'uint8_t_mavlink_version' ? 'uint8_t' : field.type, expected, actual);
    if (!ok) error(`${where}.${field.source}: C++ encoded ${JSON.stringify(expected)}, node-mavlink decoded ${String(actual)}`);
    ++compared;
  }
  return compared;
}

async function splitAndParse(buffer) {
  const splitter = new mav.MavLinkPacketSplitter();
  const parser = new mav.MavLinkPacketParser();
  const packets = [];
  parser.on('data', (p) => packets.push(p));
  const done = new Promise((resolve) => parser.on('end', resolve));
  splitter.pipe(parser);
  for (let i = 0; i < buffer.length; i += 7) splitter.write(buffer.subarray(i, i + 7));
  splitter.end();
  await done;
  return { packets, splitter };
}

async function cppToNode() {
  const { packets, splitter } = await splitAndParse(cppFrames);
  if (splitter.invalidPackages !== 0) error(`node-mavlink rejected ${splitter.invalidPackages} C++ frames (CRC)`);
  if (splitter.unknownPackagesCount !== 0) error(`node-mavlink did not know ${splitter.unknownPackagesCount} C++ frames`);
  if (packets.length !== cpp.frames.length) error(`node-mavlink found ${packets.length} of ${cpp.frames.length} C++ frames`);
  let fields = 0;
  const totalSize = cpp.frames.reduce((n, f) => n + f.size, 0);
  if (totalSize !== cppFrames.length) error(`C++ frame sizes add up to ${totalSize}, file has ${cppFrames.length} bytes`);
  packets.forEach((packet, i) => {
    const want = cpp.frames[i];
    if (!want) return;
    const where = `C++ frame ${i} ${want.name}`;
    const h = packet.header;
    if (h.magic !== 0xfd || h.msgid !== want.id || h.seq !== want.seq || h.sysid !== want.sysid ||
        h.compid !== want.compid || h.payloadLength !== want.payload_length || packet.buffer.length !== want.size) {
      error(`${where}: header differs: ${packet.debug()}`);
      return;
    }
    const clazz = REGISTRY[h.msgid];
    fields += compareFields(where, clazz, want.fields, packet.protocol.data(packet.payload, clazz));
  });
  console.log(`node-mavlink decoded ${packets.length} C++ frames, ${fields} fields compared`);
}

// ---------------------------------------------------------------------------------------------
// 2. Constants
function enumObject(mavlinkName) {
  const jsName = mavlinkName.split('_').map((w) => w[0] + w.slice(1).toLowerCase()).join('');
  for (const dialect of [mav.minimal, mav.common, mav.ardupilotmega]) {
    if (dialect[jsName] !== undefined) return dialect[jsName];
  }
  return undefined;
}

function checkConstants() {
  let checked = 0;
  for (const header of ['enums.hpp', 'autopilot_modes.hpp']) {
    const file = path.join(sourceDir, 'components', 'mavlink', 'include', 'kestrel', 'mavlink', header);
    const lines = fs.readFileSync(file, 'utf8').split('\n');
    let block = null;  // { name, values }
    for (const line of lines) {
      const open = line.match(/^namespace (\w+) \{\s*\/\/ MAVLink enum (\w+)/);
      if (open) {
        block = { enumName: open[2], object: enumObject(open[2]) };
        if (!block.object) error(`${header}: enum ${open[2]} not found in mavlink-mappings`);
        continue;
      }
      if (/^\}\s*\/\/ namespace/.test(line)) block = null;
      if (!block || !/^constexpr/.test(line)) continue;
      const c = line.match(/^constexpr std::uint\d+_t k(\w+) = (\d+);/);
      if (!c) {
        error(`${header}: cannot read the constant "${line.trim()}" (one "constexpr std::uintN_t kName = 123;" a line)`);
        continue;
      }
      const member = c[1].replace(/(.)([A-Z])/g, '$1_$2').toUpperCase();
      const value = Number(c[2]);
      if (!block.object) continue;
      if (block.object[member] !== value) {
        error(`${header}: ${block.enumName}_${member} is ${value}, mavlink-mappings says ${block.object[member]}`);
      }
      ++checked;
    }
  }
  if (checked < 50) error(`only ${checked} constants found in the headers`);
  console.log(`${checked} constants checked against mavlink-mappings`);
}

// ---------------------------------------------------------------------------------------------
// 3. node -> C++
function rng(seed) {  // mulberry32: small, seeded, deterministic
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const INT_RANGES = {
  int8_t: [-128, 127], uint8_t: [0, 255], uint8_t_mavlink_version: [0, 255], int16_t: [-32768, 32767],
  uint16_t: [0, 65535], int32_t: [-2147483648, 2147483647], uint32_t: [0, 4294967295],
};

function randomValue(type, random) {
  for (;;) {
    let v;
    if (type === 'float') v = Math.fround((random() * 2 - 1) * 1000);
    else if (type === 'double') v = (random() * 2 - 1) * 1e6;
    else if (type === 'uint64_t') v = (BigInt(Math.floor(random() * 2 ** 32)) << 32n) | BigInt(Math.floor(random() * 2 ** 32));
    else if (type === 'int64_t') v = BigInt.asIntN(64, (BigInt(Math.floor(random() * 2 ** 32)) << 32n) | BigInt(Math.floor(random() * 2 ** 32)));
    else {
      const [lo, hi] = INT_RANGES[type];
      v = lo + Math.floor(random() * (hi - lo + 1));
    }
    if (v !== 0 && v !== 0n) return v;
  }
}

function zeroValue(field) {
  if (field.type === 'char[]') return '';
  if (field.type.endsWith('[]')) return new Array(field.length).fill(0);
  return field.type.endsWith('64_t') ? 0n : 0;
}

// kind: 'full' (every field non-zero), 'no-extensions', 'zero'
function makeMessage(clazz, kind, random) {
  const msg = new clazz();
  const chars = 'node-mavlink says "hi" \\ 0123456789 abcdefghijklmnopqrstuvwxyz';
  for (const field of clazz.FIELDS) {
    if (kind === 'zero' || (kind === 'no-extensions' && field.extension)) {
      msg[field.name] = zeroValue(field);
    } else if (field.type === 'char[]') {
      const n = 1 + Math.floor(random() * field.length);
      msg[field.name] = Array.from({ length: n }, () => chars[Math.floor(random() * chars.length)]).join('');
    } else if (field.type.endsWith('[]')) {
      const base = field.type.replace('[]', '');
      msg[field.name] = Array.from({ length: field.length }, () => randomValue(base, random));
    } else {
      msg[field.name] = randomValue(field.type, random);
    }
  }
  return msg;
}

function expectedLines(clazz, msg) {
  const lines = [];
  const text = (v) => (typeof v === 'number' && Number.isNaN(v) ? 'nan' : String(v));
  for (const field of clazz.FIELDS) {
    const v = msg[field.name];
    if (field.type === 'char[]') lines.push(`text ${field.source} ${Buffer.from(v, 'latin1').toString('hex')}`);
    else if (field.type.endsWith('[]')) lines.push(`field ${field.source} ${v.map(text).join(' ')}`);
    else lines.push(`field ${field.source} ${text(v)}`);
  }
  return lines;
}

function nodeToCpp() {
  const random = rng(20240611);
  const chunks = [];
  const lines = [];
  let seq = 0, ok = 0, v1 = 0, signed = 0;
  const emit = (clazz, msg, { protocol = 'v2', sysid = 1, compid = 1 } = {}) => {
    let buffer;
    const s = seq++ & 255;
    if (protocol === 'v1') buffer = new mav.MavLinkProtocolV1(sysid, compid).serialize(msg, s);
    else if (protocol === 'signed') {
      const p = new mav.MavLinkProtocolV2(sysid, compid, mav.MavLinkProtocolV2.IFLAG_SIGNED);
      buffer = p.sign(p.serialize(msg, s), 7, mav.MavLinkPacketSignature.key('kestrel'), Date.UTC(2026, 0, 1));
    } else buffer = new mav.MavLinkProtocolV2(sysid, compid).serialize(msg, s);
    chunks.push(buffer);
    const version = protocol === 'v1' ? 1 : 2;
    lines.push(`frame ${clazz.MSG_ID} ${s} ${sysid} ${compid} ${buffer[1]} ${version} ${protocol === 'signed' ? 1 : 0}`);
    lines.push(...expectedLines(clazz, msg));
    if (protocol === 'signed') ++signed;
    else {
      ++ok;
      if (protocol === 'v1') ++v1;
    }
  };
  for (const m of cpp.messages) {
    const clazz = REGISTRY[m.id];
    if (!clazz) continue;
    for (let i = 0; i < 3; ++i) emit(clazz, makeMessage(clazz, 'full', random), { sysid: 1 + i, compid: 190 + i });
    if (clazz.FIELDS.some((f) => f.extension)) emit(clazz, makeMessage(clazz, 'no-extensions', random));
    emit(clazz, makeMessage(clazz, 'zero', random));  // node-mavlink sends this with payload length 0
  }
  // MAVLink 1, as an autopilot may send HEARTBEAT on some links (messages without extensions).
  emit(mav.minimal.Heartbeat, makeMessage(mav.minimal.Heartbeat, 'full', random), { protocol: 'v1' });
  emit(mav.common.CommandLong, makeMessage(mav.common.CommandLong, 'full', random), { protocol: 'v1', sysid: 9 });
  // A signed frame: the C++ parser must skip it (and count it), then go on.
  emit(mav.minimal.Heartbeat, makeMessage(mav.minimal.Heartbeat, 'full', random), { protocol: 'signed' });
  const nanYaw = makeMessage(mav.common.SetPositionTargetLocalNed, 'full', random);
  nanYaw.yaw = NaN;
  emit(mav.common.SetPositionTargetLocalNed, nanYaw);
  lines.push(`counters ${ok} ${v1} ${signed}`);
  fs.writeFileSync(path.join(dir, 'node_frames.bin'), Buffer.concat(chunks));
  fs.writeFileSync(path.join(dir, 'node_expected.txt'), lines.join('\n') + '\n');
  try {
    execFileSync(tool, ['check', dir], { stdio: 'inherit' });
  } catch (e) {
    error(`C++ decoding of node-mavlink frames failed (exit ${e.status})`);
  }
  console.log(`node-mavlink encoded ${ok + signed} frames (${v1} v1, ${signed} signed)`);
}

(async () => {
  await cppToNode();
  checkConstants();
  nodeToCpp();
  if (errors.length) {
    for (const e of errors.slice(0, 30)) console.error(`mismatch: ${e}`);
    fail(`${errors.length} mismatches (files kept in ${dir})`);
  }
  fs.rmSync(dir, { recursive: true, force: true });
  console.log('mavlink_node_interop: PASS');
})().catch((e) => fail(e.stack || String(e)));
