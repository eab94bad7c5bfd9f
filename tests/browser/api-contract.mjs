// Checks what a page receives against the server's own document: every /api/ response (matched
// by method and path template, validated against the schema of its status) and every WebSocket
// message (components.schemas["ws.<topic>"] for a topic's whole message, "ws.reply.<type>" for a
// direct reply, "ws.client.<type>" for what the page sends), with ajv. The document is complete: a
// path, method or status it does not declare, a JSON answer without a schema and a message
// without its ws.* schema are violations too. The violations are collected; each test
// file asserts there are none.
import { createRequire } from 'node:module';
import { join, resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const requireFromWeb = createRequire(join(resolve(here, '..', '..'), 'web', 'package.json'));
const Ajv = requireFromWeb('ajv').default;
const Ajv2020 = requireFromWeb('ajv/dist/2020').default;
const addFormats = requireFromWeb('ajv-formats').default;


const DOCUMENT_ID = 'armd-openapi';
const MAX_ERRORS_SHOWN = 3;

// The document's own "#/components/..." references, made to point into the copy added to ajv.
function anchored(schema) {
  if (Array.isArray(schema)) return schema.map(anchored);
  if (!schema || typeof schema !== 'object') return schema;
  return Object.fromEntries(Object.entries(schema).map(([key, value]) =>
    [key, key === '$ref' && typeof value === 'string' && value.startsWith('#/') ? `${DOCUMENT_ID}${value}` : anchored(value)]));
}

function templateRegex(template) {
  const pattern = template.split(/\{[^}]+\}/).map((part) => part.replace(/[.*+?^$()|[\]\\]/g, '\\$&')).join('[^/]+');
  return new RegExp(`^${pattern}$`);
}

function errorsText(errors) {
  const shown = errors.slice(0, MAX_ERRORS_SHOWN).map((e) => `${e.instancePath || '/'} ${e.message}${e.params?.additionalProperty ? ` (${e.params.additionalProperty})` : ''}`);
  return shown.join('; ') + (errors.length > MAX_ERRORS_SHOWN ? `; and ${errors.length - MAX_ERRORS_SHOWN} more` : '');
}

export class ApiContract {
  static async load(serverUrl) {
    const response = await fetch(`${serverUrl}/api/openapi.json`);
    if (!response.ok) throw new Error(`GET /api/openapi.json answered ${response.status}`);
    return new ApiContract(await response.json());
  }

  constructor(document) {
    this.document = document;
    const Validator = String(document.openapi).startsWith('3.1') ? Ajv2020 : Ajv;
    // strict: false because an OpenAPI schema may carry keywords JSON Schema does not know
    // (x-* extensions, example); ajv still rejects a schema it cannot compile.
    this.ajv = new Validator({ strict: false, allErrors: true });
    addFormats(this.ajv);
    this.ajv.addSchema({ $id: DOCUMENT_ID, components: document.components ?? {} });
    this.compiled = new Map();
    // Literal paths before templated ones, so /api/objects/stats is not taken for /api/objects/{id}.
    this.templates = Object.keys(document.paths ?? {})
      .map((template) => ({ template, regex: templateRegex(template), params: (template.match(/\{/g) ?? []).length }))
      .sort((a, b) => a.params - b.params);
    this.violations = [];
    this.pending = new Set();
    this.checked = { responses: 0, frames: 0 };
  }

  violation(text) {
    this.violations.push(text);
  }

  validator(key, schema) {
    if (!this.compiled.has(key)) {
      try {
        this.compiled.set(key, this.ajv.compile(anchored(schema)));
      } catch (error) {
        this.violation(`${key}: the document's schema does not compile: ${error.message}`);
        this.compiled.set(key, null);
      }
    }
    return this.compiled.get(key);
  }

  validate(where, key, schema, value) {
    const check = this.validator(key, schema);
    if (check && !check(value)) this.violation(`${where}: ${errorsText(check.errors)}`);
  }

  // Runs the check in the background and remembers it, so settle() can wait for every one.
  track(promise) {
    const tracked = promise.catch((error) => this.violation(`checking failed: ${error.message}`)).finally(() => this.pending.delete(tracked));
    this.pending.add(tracked);
  }

  watch(page) {
    page.on('response', (response) => this.track(this.checkResponse(response)));
    page.on('websocket', (socket) => {
      socket.on('framereceived', ({ payload }) => this.checkFrame(payload, 'server'));
      socket.on('framesent', ({ payload }) => this.checkFrame(payload, 'client'));
    });
  }

  async settle() {
    while (this.pending.size) await Promise.all([...this.pending]);
  }

  operationFor(method, path) {
    const match = this.templates.find(({ regex }) => regex.test(path));
    if (!match) return { template: null, operation: null };
    return { template: match.template, operation: this.document.paths[match.template][method] ?? null };
  }

  async checkResponse(response) {
    const url = new URL(response.url());
    if (!url.pathname.startsWith('/api/')) return;
    const method = response.request().method().toLowerCase();
    const status = String(response.status());
    const where = `${method.toUpperCase()} ${url.pathname} ${status}`;
    const { template, operation } = this.operationFor(method, url.pathname);
    if (!operation) {
      this.violation(`${where}: ${template ? 'method' : 'path'} not in the document`);
      return;
    }
    const answer = operation.responses?.[status] ?? operation.responses?.default;
    if (!answer) {
      this.violation(`${where}: status not in the document for ${template}`);
      return;
    }
    if (!(response.headers()['content-type'] ?? '').includes('json')) return;
    const schema = answer.content?.['application/json']?.schema;
    if (!schema) {
      this.violation(`${where}: a JSON body the document gives no schema`);
      return;
    }
    let body;
    try {
      body = JSON.parse(await response.text());
    } catch (error) {
      // A response the browser discarded (a navigation away) has no body to read.
      if (/No resource|Target closed|has been closed/i.test(error.message)) return;
      this.violation(`${where}: not JSON: ${error.message}`);
      return;
    }
    this.checked.responses += 1;
    this.validate(where, `${method} ${template} ${status}`, schema, body);
  }

  checkFrame(payload, from) {
    let message;
    try {
      message = JSON.parse(typeof payload === 'string' ? payload : payload.toString('utf8'));
    } catch {
      this.violation(`WebSocket ${from} frame is not JSON: ${String(payload).slice(0, 80)}`);
      return;
    }
    const isTopic = from === 'server' && typeof message.topic === 'string';
    const name = from === 'client' ? `ws.client.${message.type}` : isTopic ? `ws.${message.topic}` : `ws.reply.${message.type}`;
    const schema = this.document.components?.schemas?.[name];
    if (!schema) {
      this.violation(`WebSocket ${from} message: no components.schemas["${name}"]`);
      return;
    }
    this.checked.frames += 1;
    this.validate(`WebSocket ${name}`, name, schema, message);
  }
}
