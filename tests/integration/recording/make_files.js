// Writes MCAP files with @mcap/core (not Kestrel's writer), for the C++ reader and `kestrel play`:
//   node make_files.js NODE_MODULES KIND OUT [IN]
// KIND:
//   foreign            zstd chunks written by @mcap/core: 50 nav_msgs/Odometry on /uav1/vehicle/odometry
//                      (x = 0..49) and one geometry_msgs/PoseStamped on /uav1/planner/goal; OUT.json
//                      lists each odometry payload (hex) in order
//   foreign_plain      the same in uncompressed chunks (a spoiled byte there fails the chunk's CRC)
//   undecodable        /uav1/vehicle/odometry: a valid message, then one cut short, then a valid one
//   unknown_encoding   /uav1/vehicle/odometry with a "protobuf" schema
//   unregistered       a channel /uav1/not/a/topic
//   wrong_type         /uav1/vehicle/odometry recorded as geometry_msgs/msg/PoseStamped
//   corrupt_chunk      a copy of IN with one byte of its second chunk's records spoiled; prints the
//                      chunk's offset
'use strict';
const fs = require('fs');
const path = require('path');

const [modules, kind, out, input] = process.argv.slice(2);
const req = (m) => require(path.resolve(modules, m));
const mcap = req('@mcap/core');
const rosmsg = req('@foxglove/rosmsg');
const ser = req('@foxglove/rosmsg2-serialization');
const zstd = req('@foxglove/wasm-zstd');
const jazzy = path.resolve(modules, '@foxglove/rosmsg-msgs-common/msgdefs/ros2jazzy');

function msgText(type) {  // "nav_msgs/msg/Odometry": the definition with its dependencies
  return fs.readFileSync(path.join(jazzy, type + '.msg'), 'utf8');
}

function odometry(x) {
  const t = { sec: 1700000000 + x, nanosec: 1000 * x };
  return {
    header: { stamp: t, frame_id: 'world' },
    child_frame_id: 'base_link',
    pose: { pose: { position: { x, y: 0, z: 1 }, orientation: { x: 0, y: 0, z: 0, w: 1 } }, covariance: new Array(36).fill(0) },
    twist: { twist: { linear: { x: 0, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 0 } }, covariance: new Array(36).fill(0) },
  };
}

class FileWritable {
  constructor(file) { this.fd = fs.openSync(file, 'w'); this.pos = 0n; }
  position() { return this.pos; }
  async write(buf) { fs.writeSync(this.fd, buf); this.pos += BigInt(buf.length); }
  close() { fs.closeSync(this.fd); }
}

const qos = '- history: keep_last\n  depth: 5\n  reliability: best_effort\n  durability: volatile\n';

async function writeFile(file, channels, messages, compress) {
  await zstd.isLoaded;
  const w = new FileWritable(file);
  const writer = new mcap.McapWriter({
    writable: w,
    chunkSize: 4096,
    compressChunk: compress ? (data) => ({ compression: 'zstd', compressedData: zstd.compress(data, 3) }) : undefined,
  });
  await writer.start({ profile: 'ros2', library: 'make_files.js (@mcap/core)' });
  const ids = {};
  for (const c of channels) {
    const schemaId = await writer.registerSchema({ name: c.schema, encoding: c.encoding, data: new TextEncoder().encode(c.text) });
    ids[c.topic] = await writer.registerChannel({ topic: c.topic, schemaId, messageEncoding: 'cdr', metadata: new Map([['offered_qos_profiles', qos]]) });
  }
  let seq = 0;
  for (const m of messages) {
    const t = BigInt(1700000000000000000n) + BigInt(m.t_ms) * 1000000n;
    await writer.addMessage({ channelId: ids[m.topic], sequence: seq++, logTime: t, publishTime: t, data: m.data });
  }
  await writer.end();
  w.close();
}

const odomWriter = new ser.MessageWriter(rosmsg.parse(msgText('nav_msgs/msg/Odometry'), { ros2: true }));
const odomChannel = { topic: '/uav1/vehicle/odometry', schema: 'nav_msgs/msg/Odometry', encoding: 'ros2msg', text: msgText('nav_msgs/msg/Odometry') };

async function main() {
  if (kind === 'foreign' || kind === 'foreign_plain') {
    const goalWriter = new ser.MessageWriter(rosmsg.parse(msgText('geometry_msgs/msg/PoseStamped'), { ros2: true }));
    const messages = [];
    for (let i = 0; i < 50; i++) messages.push({ topic: odomChannel.topic, t_ms: 20 * i, data: odomWriter.writeMessage(odometry(i)) });
    messages.splice(10, 0, {
      topic: '/uav1/planner/goal', t_ms: 199,
      data: goalWriter.writeMessage({ header: { stamp: { sec: 1, nanosec: 2 }, frame_id: 'world' },
                                      pose: { position: { x: 5, y: 6, z: 1 }, orientation: { x: 0, y: 0, z: 0, w: 1 } } }),
    });
    await writeFile(out, [odomChannel, { topic: '/uav1/planner/goal', schema: 'geometry_msgs/msg/PoseStamped', encoding: 'ros2msg',
                                         text: msgText('geometry_msgs/msg/PoseStamped') }], messages, kind === 'foreign');
    const odom = messages.filter((m) => m.topic === odomChannel.topic).map((m) => Buffer.from(m.data).toString('hex'));
    fs.writeFileSync(out + '.json', JSON.stringify({ odometry: odom }));
  } else if (kind === 'undecodable') {
    const good = odomWriter.writeMessage(odometry(1));
    await writeFile(out, [odomChannel], [
      { topic: odomChannel.topic, t_ms: 0, data: good },
      { topic: odomChannel.topic, t_ms: 50, data: good.slice(0, 30) },
      { topic: odomChannel.topic, t_ms: 100, data: odomWriter.writeMessage(odometry(2)) },
    ], false);
  } else if (kind === 'unknown_encoding') {
    await writeFile(out, [{ ...odomChannel, schema: 'nav_msgs.Odometry', encoding: 'protobuf', text: 'binary' }],
                    [{ topic: odomChannel.topic, t_ms: 0, data: odomWriter.writeMessage(odometry(1)) }], false);
  } else if (kind === 'unregistered') {
    await writeFile(out, [{ ...odomChannel, topic: '/uav1/not/a/topic' }],
                    [{ topic: '/uav1/not/a/topic', t_ms: 0, data: odomWriter.writeMessage(odometry(1)) }], false);
  } else if (kind === 'wrong_type') {
    await writeFile(out, [{ ...odomChannel, schema: 'geometry_msgs/msg/PoseStamped', text: msgText('geometry_msgs/msg/PoseStamped') }],
                    [{ topic: odomChannel.topic, t_ms: 0, data: odomWriter.writeMessage(odometry(1)) }], false);
  } else if (kind === 'corrupt_chunk') {
    const buf = Buffer.from(fs.readFileSync(input));
    const reader = await mcap.McapIndexedReader.Initialize({
      readable: { size: async () => BigInt(buf.length), read: async (o, l) => buf.subarray(Number(o), Number(o + l)) },
      decompressHandlers: {},
    });
    const chunk = reader.chunkIndexes[1];
    const at = Number(chunk.chunkStartOffset + chunk.chunkLength) - 5;  // inside its (uncompressed) records
    buf[at] ^= 0x5a;
    fs.writeFileSync(out, buf);
    console.log(String(chunk.chunkStartOffset));
  } else {
    console.error(`unknown kind ${kind}`);
    process.exit(2);
  }
}

main().catch((e) => { console.error(e.stack || e); process.exit(1); });
