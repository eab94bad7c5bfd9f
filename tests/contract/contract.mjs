// The served OpenAPI document as validators: the schema of each route's answer by status, and of
// each WebSocket message (components.schemas["ws.<topic>"], ["ws.reply.<type>"],
// ["ws.client.<type>"]). Shared by the contract tests; see docs/rest.md "The contract".
import { createRequire } from 'node:module';
import { join, resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const requireFromWeb = createRequire(join(resolve(here, '..', '..'), 'web', 'package.json'));
const Ajv2020 = requireFromWeb('ajv/dist/2020').default;

const DOCUMENT_ID = 'armd:openapi';

export function contract(document) {
  // Not strict: the document carries OpenAPI's own members (paths, info) around the schemas,
  // and x-unit annotations inside them; swagger-parser checks the document's structure.
  const ajv = new Ajv2020({ strict: false, allErrors: true });
  ajv.addSchema(document, DOCUMENT_ID);
  const compiled = new Map();
  const validator = (pointer) => {
    if (!compiled.has(pointer)) compiled.set(pointer, ajv.compile({ $ref: `${DOCUMENT_ID}#${pointer}` }));
    return compiled.get(pointer);
  };
  // A JSON pointer segment inside a URI fragment: ~ and / escaped, then percent-encoded ({id}).
  const escape = (name) => encodeURIComponent(name.replaceAll('~', '~0').replaceAll('/', '~1'));
  const routes = Object.entries(document.paths).map(([pattern, operations]) => {
    const params = (pattern.match(/\{[^}]+\}/g) ?? []).length;
    const regex = new RegExp(`^${pattern.replace(/[.*+?^$()|[\]\\]/g, '\\$&').replace(/\{[^}]+\}/g, '[^/]+')}$`);
    return { pattern, operations, params, regex };
  }).sort((a, b) => a.params - b.params);

  return {
    document,
    // The route a concrete path falls to: the most literal pattern first, as the router does.
    route(path) {
      return routes.find((r) => r.regex.test(path)) ?? null;
    },
    // Validates data against the schema at a JSON pointer into the document; the errors or [].
    check(pointer, data) {
      const validate = validator(pointer);
      return validate(data) ? [] : validate.errors.map((e) => `${e.instancePath || '/'} ${e.message} ${JSON.stringify(e.params)}`);
    },
    responsePointer(pattern, method, status, mediaType) {
      return `/paths/${escape(pattern)}/${method}/responses/${status}/content/${escape(mediaType)}/schema`;
    },
    has(name) {
      return Object.hasOwn(document.components.schemas, name);
    },
    schemaPointer(name) {
      return `/components/schemas/${escape(name)}`;
    },
  };
}
