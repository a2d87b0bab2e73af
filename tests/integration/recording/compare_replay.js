// How close a replay's outputs (tools/replay: the flight's depth, camera info, odometry, goal and
// setpoints into fresh perception, map and planner) come to the flight's own, read from both MCAP
// files with @mcap/core and decoded with their schemas (ros2idl-parser + rosmsg2-serialization):
//   perception/obstacles  frames matched by header stamp (the depth frame's): how many frames both
//                         runs processed, how many give the same number of obstacles, and how far
//                         apart the matched obstacles are (position, velocity; nearest within 1 m)
//   map/local             grids matched by stamp: how many are bit for bit the same, and the share
//                         of occupied cells that differ in the others
//   planner/trajectory    how many each run wrote, and for each replay trajectory the distance from
//                         the flight's trajectory of the nearest start time (its control points)
//   node compare_replay.js FLIGHT.mcap REPLAY.mcap NODE_MODULES [--json OUT] [--require K=V ...]
// --require frames_common_min=0.9 obstacles_position_p50_max_m=0.05 ...: exit 1 when a figure is
// outside its bound (the e2e replay test's bounds), else 0.
'use strict';
const fs = require('fs');
const path = require('path');

const [flightFile, replayFile, modules, ...rest] = process.argv.slice(2);
const req = (m) => require(path.resolve(modules, m));
const mcap = req('@mcap/core');
const support = req('@mcap/support');
const ser = req('@foxglove/rosmsg2-serialization');
const ros2idl = req('@foxglove/ros2idl-parser');
const rosmsg = req('@foxglove/rosmsg');
let jsonOut = '';
const bounds = {};
for (let i = 0; i < rest.length; i++) {
  if (rest[i] === '--json') jsonOut = rest[++i];
  else if (rest[i] === '--require') {
    while (i + 1 < rest.length && rest[i + 1].includes('=')) {
      const [k, v] = rest[++i].split('=');
      bounds[k] = Number(v);
    }
  }
}

async function read(file, topics) {
  const buf = fs.readFileSync(file);
  const reader = await mcap.McapIndexedReader.Initialize({
    readable: { size: async () => BigInt(buf.length), read: async (o, l) => buf.subarray(Number(o), Number(o + l)) },
    decompressHandlers: await support.loadDecompressHandlers(),
  });
  const decoders = new Map();
  for (const [id, ch] of reader.channelsById) {
    const s = reader.schemasById.get(ch.schemaId);
    const text = new TextDecoder().decode(s.data);
    decoders.set(id, new ser.MessageReader(s.encoding === 'ros2msg' ? rosmsg.parse(text, { ros2: true }) : ros2idl.parseRos2idl(text)));
  }
  const out = {};
  for (const t of topics) out[t] = [];
  for await (const m of reader.readMessages()) {
    const topic = reader.channelsById.get(m.channelId).topic.replace(/^\/[^/]+\//, '');
    if (out[topic]) out[topic].push(decoders.get(m.channelId).readMessage(m.data));
  }
  return out;
}

const stampNs = (h) => BigInt(h.stamp.sec) * 1000000000n + BigInt(h.stamp.nsec !== undefined ? h.stamp.nsec : h.stamp.nanosec);
const dist = (a, b) => Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z);
function pct(v, q) {
  if (!v.length) return null;
  const s = [...v].sort((x, y) => x - y);
  return s[Math.min(s.length - 1, Math.ceil(q * s.length) - 1)];
}

function compareObstacles(flight, replay) {
  const byStamp = (list) => new Map(list.map((m) => [stampNs(m.header), m.obstacles]));
  const f = byStamp(flight), r = byStamp(replay);
  let common = 0, sameCount = 0, sameDynamic = 0, unmatched = 0, matched = 0;
  const dp = [], dv = [];
  for (const [stamp, fo] of f) {
    const ro = r.get(stamp);
    if (!ro) continue;
    common++;
    if (fo.length === ro.length) sameCount++;
    const dyn = (l) => l.filter((o) => o.classification === 2).length;
    if (dyn(fo) === dyn(ro)) sameDynamic++;
    const used = new Set();
    for (const a of fo) {
      let best = -1, bestD = 1.0;
      ro.forEach((b, i) => {
        const d = dist(a.position, b.position);
        if (!used.has(i) && d < bestD) { best = i; bestD = d; }
      });
      if (best < 0) { unmatched++; continue; }
      used.add(best);
      matched++;
      dp.push(bestD);
      dv.push(dist(a.velocity, ro[best].velocity));
    }
    unmatched += ro.length - used.size;
  }
  return {
    frames_flight: f.size, frames_replay: r.size, frames_common: common,
    frames_common_share: f.size ? common / f.size : 0,
    same_obstacle_count_share: common ? sameCount / common : 0,
    same_dynamic_count_share: common ? sameDynamic / common : 0,
    obstacles_matched: matched, obstacles_unmatched: unmatched,
    position_m: { p50: pct(dp, 0.5), p99: pct(dp, 0.99), max: pct(dp, 1) },
    velocity_mps: { p50: pct(dv, 0.5), p99: pct(dv, 0.99), max: pct(dv, 1) },
  };
}

function bits(bytes) {
  let n = 0;
  for (const b of bytes) for (let k = b; k; k >>= 1) n += k & 1;
  return n;
}

// A grid is stamped with the last scan it integrated and centred on the vehicle when it is sent:
// grids of the same stamp and window hold the same scans, so they are compared cell by cell.
function compareMaps(flight, replay) {
  const key = (m) => `${stampNs(m.header)} ${m.origin.x} ${m.origin.y} ${m.origin.z} ${m.size_x} ${m.size_y} ${m.size_z}`;
  const r = new Map(replay.map((m) => [key(m), m]));
  const stamps = new Set(replay.map((m) => stampNs(m.header)));
  let sameStamp = 0, common = 0, identical = 0, differing = 0, occupied = 0;
  for (const m of flight) {
    if (stamps.has(stampNs(m.header))) sameStamp++;
    const o = r.get(key(m));
    if (!o) continue;
    common++;
    const a = m.occupied, b = o.occupied;
    if (a.every((x, i) => x === b[i])) identical++;
    for (let i = 0; i < a.length; i++) differing += bits([a[i] ^ b[i]]);
    occupied += bits(a);
  }
  return { grids_flight: flight.length, grids_replay: replay.length, grids_same_stamp: sameStamp,
           grids_same_stamp_and_window: common, identical_share: common ? identical / common : 0,
           occupied_cells_differing_share: occupied ? differing / occupied : 0 };
}

function compareTrajectories(flight, replay) {
  const t = (m) => Number(m.start_time.sec) + Number(m.start_time.nsec !== undefined ? m.start_time.nsec : m.start_time.nanosec) * 1e-9;
  const d = [];
  for (const m of replay) {
    let best = null;
    for (const f of flight) if (!best || Math.abs(t(f) - t(m)) < Math.abs(t(best) - t(m))) best = f;
    if (!best || Math.abs(t(best) - t(m)) > 0.5) continue;
    const n = Math.min(best.control_points.length, m.control_points.length);
    if (!n) continue;
    let sum = 0;
    for (let i = 0; i < n; i++) sum += dist(best.control_points[i], m.control_points[i]);
    d.push(sum / n);
  }
  return { trajectories_flight: flight.length, trajectories_replay: replay.length, compared: d.length,
           mean_control_point_distance_m: { p50: pct(d, 0.5), p99: pct(d, 0.99) } };
}

(async () => {
  const topics = ['perception/obstacles', 'map/local', 'planner/trajectory'];
  const f = await read(flightFile, topics);
  const r = await read(replayFile, topics);
  const result = {
    obstacles: compareObstacles(f['perception/obstacles'], r['perception/obstacles']),
    local_map: compareMaps(f['map/local'], r['map/local']),
    trajectories: compareTrajectories(f['planner/trajectory'], r['planner/trajectory']),
  };
  console.log(JSON.stringify(result, null, 1));
  if (jsonOut) fs.writeFileSync(jsonOut, JSON.stringify(result, null, 1));
  const figure = {
    frames_common_min: result.obstacles.frames_common_share,
    same_obstacle_count_min: result.obstacles.same_obstacle_count_share,
    obstacles_position_p50_max_m: result.obstacles.position_m.p50,
    obstacles_position_p99_max_m: result.obstacles.position_m.p99,
    trajectories_replay_min: result.trajectories.trajectories_replay,
  };
  let failed = 0;
  for (const [k, v] of Object.entries(bounds)) {
    const got = figure[k];
    const ok = got !== undefined && got !== null && (k.includes('_min') ? got >= v : got <= v);
    console.log(`${ok ? 'ok  ' : 'FAIL'} ${k}: ${got} (bound ${v})`);
    if (!ok) failed++;
  }
  process.exit(failed ? 1 : 0);
})().catch((e) => { console.log(`FAIL ${e.stack || e}`); process.exit(1); });
