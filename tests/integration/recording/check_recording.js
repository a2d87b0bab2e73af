// Checks an MCAP recording with readers Kestrel did not write: @mcap/core (+ @mcap/support for
// zstd/lz4) reads it summary-first and by streaming; every message is decoded with its channel's
// own schema, as Foxglove does (ros2msg through @foxglove/rosmsg2-serialization; ros2idl through
// @foxglove/ros2idl-parser + rosmsg2-serialization and again through @foxglove/omgidl-parser +
// @foxglove/omgidl-serialization).
//
//   node check_recording.js FILE NODE_MODULES [options]
//     --publisher-counts      message counts per topic must equal what the publishers sent, counted
//                             on their side: each component's last system/health (state STOPPING)
//     --expect-topics a,b     these registry topics must have messages
//     --ros2msg-dir DIR       each vendored .msg must be ROS 2 Jazzy's (rosmsg-msgs-common's) text
//     --json OUT              per-topic counts for the caller
// Exit 0 when every check passes; the failures are printed.
'use strict';
const fs = require('fs');
const path = require('path');

const [file, modules, ...rest] = process.argv.slice(2);
if (!file || !modules) {
  console.error('usage: node check_recording.js FILE NODE_MODULES [--publisher-counts] [--expect-topics a,b] ' +
                '[--ros2msg-dir DIR] [--json OUT]');
  process.exit(2);
}
const opt = { counts: false, expect: [], ros2msgDir: '', json: '' };
for (let i = 0; i < rest.length; i++) {
  if (rest[i] === '--publisher-counts') opt.counts = true;
  else if (rest[i] === '--expect-topics') opt.expect = rest[++i].split(',').filter((s) => s);
  else if (rest[i] === '--ros2msg-dir') opt.ros2msgDir = rest[++i];
  else if (rest[i] === '--json') opt.json = rest[++i];
  else { console.error(`unknown option ${rest[i]}`); process.exit(2); }
}
let mcap, support, rosmsg, ros2ser, ros2idl, omgParser, omgSer;
try {
  const req = (m) => require(path.resolve(modules, m));
  mcap = req('@mcap/core');
  support = req('@mcap/support');
  rosmsg = req('@foxglove/rosmsg');
  ros2ser = req('@foxglove/rosmsg2-serialization');
  ros2idl = req('@foxglove/ros2idl-parser');
  omgParser = req('@foxglove/omgidl-parser');
  omgSer = req('@foxglove/omgidl-serialization');
} catch (e) {
  console.error(`cannot load the decoders from ${modules} (${e.message}): run "npm ci --prefix tests/js"`);
  process.exit(2);
}

const failures = [];
const fail = (what) => failures.push(what);
const IDL_HEADER = /={80}\nIDL: [a-zA-Z][\w]+(?:\/[a-zA-Z][\w]+)*/g;

// One or two decoders per schema, as Foxglove builds them.
function decodersFor(schema) {
  const text = new TextDecoder().decode(schema.data);
  if (schema.encoding === 'ros2msg') {
    return [['rosmsg2', new ros2ser.MessageReader(rosmsg.parse(text, { ros2: true }))]];
  }
  if (schema.encoding === 'ros2idl') {
    const omgName = schema.name.replaceAll('/', '::');
    return [
      ['ros2idl+rosmsg2', new ros2ser.MessageReader(ros2idl.parseRos2idl(text))],
      ['omgidl', new omgSer.MessageReader(omgName, omgParser.parseIDL(text.replaceAll(IDL_HEADER, '')))],
    ];
  }
  throw new Error(`schema ${schema.name}: unexpected encoding ${schema.encoding}`);
}

function stampNs(stamp) {
  if (!stamp) return undefined;
  const nsec = stamp.nanosec !== undefined ? stamp.nanosec : stamp.nsec;
  return BigInt(stamp.sec) * 1000000000n + BigInt(nsec);
}

function checkVendoredMsg(dir) {
  const jazzy = path.resolve(modules, '@foxglove/rosmsg-msgs-common/msgdefs/ros2jazzy');
  let n = 0;
  for (const pkg of fs.readdirSync(dir)) {
    const msgDir = path.join(dir, pkg, 'msg');
    if (!fs.existsSync(msgDir)) continue;
    for (const f of fs.readdirSync(msgDir)) {
      const mine = fs.readFileSync(path.join(msgDir, f), 'utf8');
      const theirs = fs.readFileSync(path.join(jazzy, pkg, 'msg', f), 'utf8');
      // rosmsg-msgs-common stores each type with its dependencies appended, and a newline more
      // after a definition that has none: the type's own text is what precedes the first delimiter.
      const root = theirs.split('\n' + '='.repeat(80) + '\n')[0];
      if (root !== mine && root !== mine + '\n') fail(`${pkg}/msg/${f} is not ROS 2 Jazzy's text`);
      n++;
    }
  }
  console.log(`ros2msg: ${n} vendored definitions are ROS 2 Jazzy's own text`);
}

// The publishers' own counts: each component's last health message (its final one, sent while
// stopping) lists what it published per topic; that final message itself is not in its count.
function publisherCounts(healthMessages) {
  const last = new Map();
  const healthPerComponent = new Map();
  for (const h of healthMessages) {
    last.set(h.component_name, h);
    healthPerComponent.set(h.component_name, (healthPerComponent.get(h.component_name) || 0) + 1);
  }
  const published = new Map();  // topic -> count
  const unchecked = new Map();  // topic -> components without a final health
  for (const [name, h] of last) {
    const final = h.state === 4;
    for (const t of h.topics) {
      if (t.direction !== 0 || t.topic === 'system/health') continue;
      if (!final) unchecked.set(t.topic, [...(unchecked.get(t.topic) || []), name]);
      published.set(t.topic, (published.get(t.topic) || 0) + Number(t.count));
    }
    const healthStat = h.topics.find((t) => t.topic === 'system/health' && t.direction === 0);
    if (final && healthStat) {
      const sent = Number(healthStat.count) + 1;
      const got = healthPerComponent.get(name);
      const line = `system/health of ${name}: recorded ${got}, published ${sent}`;
      console.log(`  ${got === sent ? 'ok  ' : 'FAIL'} ${line}`);
      if (got !== sent) fail(line);
    } else if (!final) {
      console.log(`  --   ${name}: no final health in the recording (it outlived the recorder): not counted`);
    }
  }
  return { published, unchecked };
}

async function main() {
  const buf = fs.readFileSync(file);
  const decompressHandlers = await support.loadDecompressHandlers();
  const readable = {
    size: async () => BigInt(buf.length),
    read: async (offset, length) => buf.subarray(Number(offset), Number(offset + length)),
  };
  const reader = await mcap.McapIndexedReader.Initialize({ readable, decompressHandlers });
  const stats = reader.statistics;
  if (!stats) fail('no statistics record in the summary');
  if (reader.chunkIndexes.length === 0) fail('no chunk indexes');
  if (stats && Number(stats.chunkCount) !== reader.chunkIndexes.length) fail('statistics chunk count != chunk indexes');
  if (reader.header.profile !== 'ros2') fail(`profile '${reader.header.profile}', expected ros2`);
  console.log(`${file}: ${reader.chunkIndexes.length} chunks (${[...new Set(reader.chunkIndexes.map((c) => c.compression))]}), ` +
              `${reader.channelsById.size} channels, ${stats ? stats.messageCount : '?'} messages, ${buf.length} bytes`);

  const decoders = new Map();
  for (const [id, ch] of reader.channelsById) {
    if (ch.messageEncoding !== 'cdr') fail(`${ch.topic}: message encoding ${ch.messageEncoding}`);
    if (!ch.metadata.get('offered_qos_profiles')) fail(`${ch.topic}: no offered_qos_profiles`);
    decoders.set(id, decodersFor(reader.schemasById.get(ch.schemaId)));
  }
  const counts = new Map();   // topic -> messages
  const badStamp = new Map();  // topic -> messages whose publish time is not the header stamp
  const health = [];
  for await (const m of reader.readMessages()) {
    const ch = reader.channelsById.get(m.channelId);
    counts.set(ch.topic, (counts.get(ch.topic) || 0) + 1);
    let first;
    for (const [how, d] of decoders.get(m.channelId)) {
      try {
        const v = d.readMessage(m.data);
        if (first === undefined) first = v;
      } catch (e) {
        if (!counts.failedDecodes) counts.failedDecodes = 0;
        if (counts.failedDecodes++ < 5) fail(`${ch.topic}: a message does not decode with ${how}: ${e.message}`);
      }
    }
    if (first && first.header && first.header.stamp) {
      const s = stampNs(first.header.stamp);
      if (s !== m.publishTime) badStamp.set(ch.topic, (badStamp.get(ch.topic) || 0) + 1);
    }
    if (ch.topic.endsWith('/system/health') && first) health.push(first);
  }
  // The stream reader reads every record in order and checks the data section CRC.
  const stream = new mcap.McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(buf);
  let streamed = 0;
  for (let r; (r = stream.nextRecord());) if (r.type === 'Message') streamed++;
  if (!stream.done()) fail('the stream reader did not reach the end of the file');

  let total = 0;
  for (const [id, ch] of reader.channelsById) {
    const n = counts.get(ch.topic) || 0;
    total += n;
    if (stats && Number(stats.channelMessageCounts.get(id) || 0n) !== n) fail(`${ch.topic}: statistics count differs`);
  }
  if (streamed !== total) fail(`the stream reader found ${streamed} messages, the indexed reader ${total}`);
  for (const [topic, n] of badStamp) fail(`${topic}: ${n} messages whose publish time is not their header stamp`);
  console.log(`decoded ${total} messages on ${counts.size} topics with their own schemas; publish time = header stamp`);
  for (const t of opt.expect) {
    if (![...counts.keys()].some((k) => k.endsWith('/' + t))) fail(`no messages on ${t}`);
  }
  if (opt.ros2msgDir) checkVendoredMsg(opt.ros2msgDir);
  const report = {};
  if (opt.counts) {
    const { published, unchecked } = publisherCounts(health);
    for (const [topic, sent] of [...published].sort()) {
      const recorded = [...counts].filter(([k]) => k.endsWith('/' + topic)).reduce((a, [, n]) => a + n, 0);
      report[topic] = { recorded, published: sent, unchecked: unchecked.has(topic) };
      if (unchecked.has(topic)) {
        console.log(`  --   ${topic}: recorded ${recorded}; published by ${unchecked.get(topic)} without a final health`);
        continue;
      }
      const line = `${topic}: recorded ${recorded}, published ${sent}`;
      console.log(`  ${recorded === sent ? 'ok  ' : 'FAIL'} ${line}`);
      if (recorded !== sent) fail(line);
    }
  }
  if (opt.json) fs.writeFileSync(opt.json, JSON.stringify({ counts: Object.fromEntries(counts), publishers: report }, null, 1));
  if (failures.length) {
    for (const f of failures) console.log(`FAIL ${f}`);
    process.exit(1);
  }
  console.log('PASS');
}

main().catch((e) => {
  console.log(`FAIL ${e.stack || e}`);
  process.exit(1);
});
