// GET /api/openapi.json of a real `armd serve --sim` passes swagger-parser's validation of
// OpenAPI 3.1, and every schema in it compiles.
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { join, resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

import { startArmd, stopArmd } from '../browser/harness.mjs';
import { contract } from './contract.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const requireFromWeb = createRequire(join(resolve(here, '..', '..'), 'web', 'package.json'));
const SwaggerParser = requireFromWeb('@apidevtools/swagger-parser');

const server = await startArmd();
after(() => stopArmd(server));
const document = await (await fetch(`${server.url}/api/openapi.json`)).json();

test('the document is valid OpenAPI 3.1', async () => {
  assert.equal(document.openapi, '3.1.0');
  await SwaggerParser.validate(structuredClone(document));
});

test('every answer has a schema that compiles, and every object is typed and lists what it requires', () => {
  const c = contract(document);
  const untyped = [];
  const walk = (schema, where) => {
    if (!schema || typeof schema !== 'object') return;
    if (schema.type === 'object' && schema.properties && !schema.required) untyped.push(`${where}: no required`);
    if (schema.type === 'object' && !schema.properties && !schema.additionalProperties) untyped.push(`${where}: untyped object`);
    for (const [key, value] of Object.entries(schema)) {
      if (key === 'enum' || key === 'const' || key === 'x-armd-codes') continue;
      if (typeof value === 'object') walk(value, `${where}/${key}`);
    }
  };
  for (const [pattern, operations] of Object.entries(document.paths)) {
    for (const [method, operation] of Object.entries(operations)) {
      for (const [status, answer] of Object.entries(operation.responses)) {
        for (const [type, { schema }] of Object.entries(answer.content ?? {})) {
          assert.ok(schema, `${method} ${pattern} ${status} ${type} has no schema`);
          c.check(c.responsePointer(pattern, method, status, type), null);  // compiles: every $ref resolves
        }
      }
      const codes = Object.keys(operation.responses).filter((s) => Number(s) >= 400);
      assert.ok(codes.includes('401'), `${method} ${pattern} lists no 401`);
    }
  }
  walk(document.components.schemas, 'components');
  for (const [pattern, operations] of Object.entries(document.paths)) {
    for (const [method, operation] of Object.entries(operations)) walk(operation.responses, `${method} ${pattern}`);
  }
  assert.deepEqual(untyped, []);
});

test('every WebSocket topic and message has its schema', () => {
  const c = contract(document);
  for (const topic of ['ir', 'joints', 'link', 'job', 'object', 'lease', 'carried_object', 'firmware', 'sensor_sweep', 'supply', 'program_run', 'program_step']) {
    assert.ok(c.has(`ws.${topic}`), `ws.${topic}`);
  }
  for (const type of ['auth', 'subscribe', 'unsubscribe', 'jog_keepalive']) assert.ok(c.has(`ws.client.${type}`), type);
  for (const type of ['auth_ok', 'subscribed', 'unsubscribed', 'error', 'jog_keepalive']) assert.ok(c.has(`ws.reply.${type}`), type);
  assert.ok(c.check(c.schemaPointer('ws.ir'), { topic: 'ir', seq: 1, t: 1.5, data: { raw: 1 } }).length > 0);
  assert.equal(document.components.schemas.WsMessage.oneOf.length, 17);
  assert.deepEqual(c.check(c.schemaPointer('WsMessage'), { type: 'error', code: 'bad_request', message: 'x' }), []);
  assert.deepEqual(c.check(c.schemaPointer('WsClientMessage'), { type: 'subscribe', topics: ['ir'] }), []);
});
