// The round trip's judge: recording B (made while `kestrel play` replayed A) must hold A's
// messages: per topic the same count, in the same order, with the same payload bytes; and across
// topics the same order, except between messages A logged less than --same-time-ms apart (published
// at the same moment by different writers, they reach a recorder by different DDS threads).
//   node compare_recordings.js A.mcap B.mcap NODE_MODULES [--same-time-ms 2] [--timing-json OUT]
//        [--a-topics a,b] [--a-start-s S] [--any-vehicle]
// --a-topics / --a-start-s: only A's messages on these registry topics, logged at least S after A's
// first message (what `kestrel play --topics ... --start S` plays); --any-vehicle compares topics by
// registry name (`kestrel play --vehicle`).
// --timing-json: how far B's messages are from A's timing (each message's log time since the first
// message of its file, B's minus A's, in ms: p50 / p99 / max of its size), for the benchmark.
'use strict';
const fs = require('fs');
const path = require('path');

const [a, b, modules, ...rest] = process.argv.slice(2);
const option = (name) => { const i = rest.indexOf(name); return i < 0 ? undefined : rest[i + 1]; };
const sameTimeMs = option('--same-time-ms') !== undefined ? Number(option('--same-time-ms')) : 2;
const timingJson = option('--timing-json');
const aTopics = option('--a-topics') ? option('--a-topics').split(',') : null;
const aStartS = option('--a-start-s') !== undefined ? Number(option('--a-start-s')) : 0;
const anyVehicle = rest.includes('--any-vehicle');
const registryName = (topic) => topic.replace(/^\/[^/]+\//, '');
const mcap = require(path.resolve(modules, '@mcap/core'));
const support = require(path.resolve(modules, '@mcap/support'));

// Messages in file order (as recorded, which is the order play publishes them in).
async function messages(file, dh) {
  const buf = fs.readFileSync(file);
  const r = new mcap.McapStreamReader({ decompressHandlers: dh, validateCrcs: true });
  r.append(buf);
  const channels = new Map();
  const out = [];
  for (let rec; (rec = r.nextRecord());) {
    if (rec.type === 'Channel') channels.set(rec.id, rec.topic);
    if (rec.type === 'Message') {
      const topic = channels.get(rec.channelId);
      out.push({ topic: anyVehicle ? registryName(topic) : topic, log: rec.logTime, data: Buffer.from(rec.data) });
    }
  }
  if (!r.done()) throw new Error(`${file}: the stream reader did not reach the end`);
  return out;
}

(async () => {
  const dh = await support.loadDecompressHandlers();
  let A = await messages(a, dh);
  const B = await messages(b, dh);
  if (A.length && (aTopics || aStartS > 0)) {
    const first = A.reduce((m, x) => (x.log < m ? x.log : m), A[0].log);  // play's start counts from the earliest
    const from = first + BigInt(Math.round(aStartS * 1e9));
    A = A.filter((x) => x.log >= from && (!aTopics || aTopics.includes(registryName(x.topic))));
  }
  const failures = [];
  const byTopic = (list) => {
    const m = new Map();
    for (const x of list) m.set(x.topic, [...(m.get(x.topic) || []), x]);
    return m;
  };
  const ta = byTopic(A), tb = byTopic(B);
  for (const [topic, list] of ta) {
    const other = tb.get(topic) || [];
    let same = 0;
    while (same < list.length && same < other.length && list[same].data.equals(other[same].data)) same++;
    const ok = list.length === other.length && same === list.length;
    console.log(`${ok ? 'ok  ' : 'FAIL'} ${topic}: ${list.length} in A, ${other.length} in B, the first ${same} identical`);
    if (!ok) failures.push(topic);
  }
  for (const topic of tb.keys()) if (!ta.has(topic)) failures.push(`${topic} only in B`);
  if (timingJson && A.length && B.length) {
    const a0 = A[0].log, b0 = B[0].log;
    const err = [];
    for (const [topic, list] of ta) {
      const other = tb.get(topic) || [];
      for (let i = 0; i < Math.min(list.length, other.length); i++) {
        err.push(Math.abs(Number((other[i].log - b0) - (list[i].log - a0)) / 1e6));
      }
    }
    err.sort((x, y) => x - y);
    const at = (q) => err[Math.min(err.length - 1, Math.ceil(q * err.length) - 1)];
    const t = { messages: err.length, p50_ms: at(0.5), p99_ms: at(0.99), max_ms: err[err.length - 1] };
    fs.writeFileSync(timingJson, JSON.stringify(t, null, 1));
    console.log(`timing: B's messages from A's recorded times p50 ${t.p50_ms.toFixed(2)} / p99 ${t.p99_ms.toFixed(2)} ms`);
  }
  // Across topics: B must list A's messages in A's order, up to swaps of messages A logged at
  // (nearly) the same time. Each message is identified by its topic and its index on that topic.
  const key = (x, counters) => {
    const i = counters.get(x.topic) || 0;
    counters.set(x.topic, i + 1);
    return `${x.topic}#${i}`;
  };
  const ca = new Map(), cb = new Map();
  const posA = new Map(A.map((x, i) => [key(x, ca), i]));
  const orderB = B.map((x) => posA.get(key(x, cb)));
  let swaps = 0, late = 0, largest = 0;
  for (let i = 1; i < orderB.length; i++) {
    const p = orderB[i - 1], q = orderB[i];
    if (p === undefined || q === undefined || q > p) continue;
    const gapMs = Number(A[p].log - A[q].log) / 1e6;
    largest = Math.max(largest, gapMs);
    if (gapMs < sameTimeMs) swaps++;
    else {
      late++;
      if (late <= 5) failures.push(`B has A's message ${p} (${A[p].topic}) before ${q} (${A[q].topic}), logged ${gapMs.toFixed(1)} ms apart in A`);
    }
  }
  console.log(`${A.length} messages in A, ${B.length} in B; across topics the same order except ${swaps} neighbours ` +
              `A logged less than ${sameTimeMs} ms apart (the largest swap: ${largest.toFixed(1)} ms)`);
  if (failures.length) {
    for (const f of failures) console.log(`FAIL ${f}`);
    process.exit(1);
  }
  console.log('PASS');
})().catch((e) => { console.log(`FAIL ${e.stack || e}`); process.exit(1); });
