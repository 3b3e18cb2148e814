// The Foxglove WebSocket protocol (subprotocol foxglove.sdk.v1) as a browser client speaks
// it, and a protobuf decoder driven by the schemas the server advertises: the page reads the
// same channels, services and parameters Foxglove does, and knows no message layout of its own.


// ---- protobuf: the wire format, then messages decoded by their FileDescriptorSet ----------

class Reader {
  constructor(bytes) {
    this.b = bytes;
    this.v = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    this.p = 0;
  }
  done() { return this.p >= this.b.length; }
  varint() {
    // Up to 64 bits as a Number (exact below 2^53, which every count and id here is).
    let x = 0, mul = 1, byte;
    do {
      if (this.p >= this.b.length) throw new Error("truncated varint");
      byte = this.b[this.p++];
      x += (byte & 0x7f) * mul;
      mul *= 128;
    } while (byte & 0x80);
    return x;
  }
  fixed32() { const x = this.v.getUint32(this.p, true); this.p += 4; return x; }
  float() { const x = this.v.getFloat32(this.p, true); this.p += 4; return x; }
  double() { const x = this.v.getFloat64(this.p, true); this.p += 8; return x; }
  bytes() {
    const n = this.varint();
    if (this.p + n > this.b.length) throw new Error("truncated field");
    const out = this.b.subarray(this.p, this.p + n);
    this.p += n;
    return out;
  }
  skip(wire) {
    if (wire === 0) this.varint();
    else if (wire === 1) this.p += 8;
    else if (wire === 2) this.bytes();
    else if (wire === 5) this.p += 4;
    else throw new Error("unsupported wire type " + wire);
  }
}

const utf8 = new TextDecoder();

// descriptor.proto's numbers, for reading the schemas themselves.
const T = { DOUBLE: 1, FLOAT: 2, INT64: 3, UINT64: 4, INT32: 5, FIXED64: 6, FIXED32: 7,
  BOOL: 8, STRING: 9, MESSAGE: 11, BYTES: 12, UINT32: 13, ENUM: 14, SFIXED32: 15,
  SFIXED64: 16, SINT32: 17, SINT64: 18 };
const REPEATED = 3;

function readFields(bytes, handlers) {
  const r = new Reader(bytes);
  while (!r.done()) {
    const key = r.varint();
    const field = Math.floor(key / 8), wire = key & 7;
    const h = handlers[field];
    if (h && wire === 2) h(r.bytes());
    else if (h && wire === 0) h(r.varint());
    else r.skip(wire);
  }
}

// A registry of message types from a serialised FileDescriptorSet: full name -> fields.
export class Schemas {
  constructor() { this.types = new Map(); }
  add(descriptorSet) {
    readFields(descriptorSet, {
      1: (file) => {
        let pkg = "";
        const messages = [];
        readFields(file, { 2: (b) => { pkg = utf8.decode(b); }, 4: (m) => messages.push(m) });
        for (const m of messages) this.addMessage(pkg ? "." + pkg : "", m);
      },
    });
  }
  addMessage(scope, bytes) {
    let name = "";
    const fields = [], nested = [];
    readFields(bytes, {
      1: (b) => { name = utf8.decode(b); },
      2: (f) => {
        const d = { name: "", number: 0, label: 1, type: 0, typeName: "" };
        readFields(f, {
          1: (b) => { d.name = utf8.decode(b); },
          3: (v) => { d.number = v; },
          4: (v) => { d.label = v; },
          5: (v) => { d.type = v; },
          6: (b) => { d.typeName = utf8.decode(b); },
        });
        fields.push(d);
      },
      3: (m) => nested.push(m),
    });
    const full = scope + "." + name;
    const byNumber = new Map(fields.map((f) => [f.number, f]));
    this.types.set(full, { name: full, fields, byNumber });
    for (const m of nested) this.addMessage(full, m);
  }
  // Decodes `bytes` as message `name` (with or without the leading dot) into a plain object:
  // repeated fields as arrays, bytes as Uint8Array, enums as numbers.
  decode(name, bytes) {
    const type = this.types.get(name.startsWith(".") ? name : "." + name);
    if (!type) throw new Error("unknown message type " + name);
    // Fields at their default value are not on the wire (proto3): start from the defaults.
    const out = {};
    for (const f of type.fields) {
      if (f.label === REPEATED) out[f.name] = [];
      else if (f.type === T.STRING) out[f.name] = "";
      else if (f.type === T.BYTES) out[f.name] = new Uint8Array(0);
      else if (f.type === T.BOOL) out[f.name] = false;
      else if (f.type !== T.MESSAGE) out[f.name] = 0;
    }
    const r = new Reader(bytes);
    while (!r.done()) {
      const key = r.varint();
      const number = Math.floor(key / 8), wire = key & 7;
      const f = type.byNumber.get(number);
      if (!f) { r.skip(wire); continue; }
      const put = (v) => { if (f.label === REPEATED) out[f.name].push(v); else out[f.name] = v; };
      if (wire === 2 && f.type !== T.STRING && f.type !== T.BYTES && f.type !== T.MESSAGE) {
        // A packed repeated scalar.
        const inner = new Reader(r.bytes());
        while (!inner.done()) put(scalar(inner, f.type));
      } else if (f.type === T.MESSAGE) {
        put(this.decode(f.typeName, r.bytes()));
      } else if (f.type === T.STRING) {
        put(utf8.decode(r.bytes()));
      } else if (f.type === T.BYTES) {
        put(r.bytes());
      } else {
        put(scalar(r, f.type));
      }
    }
    return out;
  }
}

function scalar(r, type) {
  switch (type) {
    case T.DOUBLE: return r.double();
    case T.FLOAT: return r.float();
    case T.FIXED32: return r.fixed32();
    case T.SFIXED32: return r.fixed32() | 0;
    case T.FIXED64: case T.SFIXED64: { const lo = r.fixed32(), hi = r.fixed32(); return hi * 4294967296 + lo; }
    case T.BOOL: return r.varint() !== 0;
    case T.SINT32: case T.SINT64: { const z = r.varint(); return z % 2 ? -(z + 1) / 2 : z / 2; }
    default: return r.varint();
  }
}

// ---- the Foxglove WebSocket protocol ------------------------------------------------------

export const SUBPROTOCOL = "foxglove.sdk.v1";

function base64Bytes(text) {
  const s = atob(text);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}

// One connection. Callbacks: onOpen(serverInfo), onClose(), onMessage(topic, object, logTimeNs),
// onStatus(level, message), onParameters(list), onServices(names), onTime(ns).
export class FoxgloveClient {
  constructor(url, callbacks) {
    this.cb = callbacks;
    this.channels = new Map();   // id -> channel
    this.services = new Map();   // name -> service
    this.subs = new Map();       // subscription id -> channel
    this.wanted = new Set();     // topics to subscribe to when advertised
    this.calls = new Map();      // call id -> {resolve, reject}
    this.schemas = new Schemas();
    this.nextSub = 1;
    this.nextCall = 1;
    this.nextChannel = 1;
    this.ws = new WebSocket(url, [SUBPROTOCOL]);
    this.ws.binaryType = "arraybuffer";
    this.ws.onmessage = (e) => this.handle(e.data);
    this.ws.onclose = (e) => {
      for (const c of this.calls.values()) c.reject(new Error("the connection closed"));
      this.calls.clear();
      if (this.cb.onClose) this.cb.onClose(e.code, e.reason);
    };
  }
  send(obj) { if (this.ws.readyState === 1) this.ws.send(JSON.stringify(obj)); }
  subscribe(topic) {
    this.wanted.add(topic);
    for (const c of this.channels.values()) if (c.topic === topic) this.subscribeChannel(c);
  }
  subscribeChannel(c) {
    for (const ch of this.subs.values()) if (ch.id === c.id) return;
    const id = this.nextSub++;
    this.subs.set(id, c);
    this.send({ op: "subscribe", subscriptions: [{ id, channelId: c.id }] });
  }
  handle(data) {
    if (typeof data === "string") return this.handleText(JSON.parse(data));
    const b = new Uint8Array(data);
    const v = new DataView(data);
    const op = b[0];
    if (op === 1) {
      const c = this.subs.get(v.getUint32(1, true));
      if (!c) return;
      const ns = Number(v.getBigUint64(5, true));
      const payload = b.subarray(13);
      let msg;
      try {
        msg = c.encoding === "protobuf" ? this.schemas.decode(c.schemaName, payload)
          : JSON.parse(utf8.decode(payload));
      } catch (err) {
        if (this.cb.onStatus) this.cb.onStatus(2, `cannot read a message on ${c.topic}: ${err.message}`);
        return;
      }
      if (this.cb.onMessage) this.cb.onMessage(c.topic, msg, ns);
    } else if (op === 2) {
      if (this.cb.onTime) this.cb.onTime(Number(v.getBigUint64(1, true)));
    } else if (op === 3) {
      const call = v.getUint32(5, true);
      const n = v.getUint32(9, true);
      const payload = utf8.decode(b.subarray(13 + n));
      const c = this.calls.get(call);
      if (c) { this.calls.delete(call); c.resolve(payload ? JSON.parse(payload) : {}); }
    }
  }
  handleText(m) {
    switch (m.op) {
      case "serverInfo":
        this.serverInfo = m;
        if (this.cb.onOpen) this.cb.onOpen(m);
        break;
      case "advertise":
        for (const c of m.channels) {
          this.channels.set(c.id, c);
          if (c.schemaEncoding === "protobuf" && c.schema) this.schemas.add(base64Bytes(c.schema));
          if (this.wanted.has(c.topic)) this.subscribeChannel(c);
        }
        break;
      case "unadvertise":
        for (const id of m.channelIds) this.channels.delete(id);
        for (const [sub, c] of this.subs) if (m.channelIds.includes(c.id)) this.subs.delete(sub);
        break;
      case "advertiseServices":
        for (const s of m.services) this.services.set(s.name, s);
        if (this.cb.onServices) this.cb.onServices([...this.services.keys()]);
        break;
      case "parameterValues":
        if (this.cb.onParameters) this.cb.onParameters(m.parameters);
        break;
      case "status":
        if (this.cb.onStatus) this.cb.onStatus(m.level, m.message);
        break;
      case "serviceCallFailure": {
        const c = this.calls.get(m.callId);
        if (c) { this.calls.delete(m.callId); c.reject(new Error(m.message)); }
        break;
      }
      default:
        break;
    }
  }
  // Calls service `name` with a JSON request; resolves with the JSON answer, rejects with the
  // server's refusal.
  call(name, request) {
    const s = this.services.get(name);
    if (!s) return Promise.reject(new Error(`the server offers no service ${name}`));
    const id = this.nextCall++;
    const enc = new TextEncoder();
    const encoding = enc.encode("json");
    const payload = enc.encode(JSON.stringify(request));
    const buf = new Uint8Array(13 + encoding.length + payload.length);
    const v = new DataView(buf.buffer);
    buf[0] = 2;
    v.setUint32(1, s.id, true);
    v.setUint32(5, id, true);
    v.setUint32(9, encoding.length, true);
    buf.set(encoding, 13);
    buf.set(payload, 13 + encoding.length);
    return new Promise((resolve, reject) => {
      this.calls.set(id, { resolve, reject });
      this.ws.send(buf);
    });
  }
  getParameters() { this.send({ op: "getParameters", parameterNames: [], id: "page" }); }
  watchParameters(names) { this.send({ op: "subscribeParameterUpdates", parameterNames: names }); }
  setParameter(name, value) {
    this.send({ op: "setParameters", id: "page-set", parameters: [{ name, value }] });
  }
  playback(pause, speed) {
    const rid = new TextEncoder().encode("page");
    const buf = new Uint8Array(19 + rid.length);
    const v = new DataView(buf.buffer);
    buf[0] = 3;
    buf[1] = pause ? 1 : 0;
    v.setFloat32(2, speed, true);
    buf[6] = 0;
    v.setBigUint64(7, 0n, true);
    v.setUint32(15, rid.length, true);
    buf.set(rid, 19);
    this.ws.send(buf);
  }
}
