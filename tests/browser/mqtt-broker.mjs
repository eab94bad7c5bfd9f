// Debian's mosquitto for the browser tests, as tests/mqtt/broker.hpp starts it for the C++ ones: a
// free loopback port, no anonymous clients, a password file and an ACL with the users
//   cell    readwrite armd/#   the armd cells
//   viewer  read armd/#        the plant view, which may only watch
// Passwords are `<user>-secret`, each also in a file for --mqtt-password-file.
import { spawn, execFile } from 'node:child_process';
import { createConnection, createServer } from 'node:net';
import { chmod, mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { until } from './harness.mjs';

const USERS = ['cell', 'viewer'];
const MOSQUITTO = process.env.ARMD_MOSQUITTO ?? 'mosquitto';
const MOSQUITTO_PASSWD = process.env.ARMD_MOSQUITTO_PASSWD ?? 'mosquitto_passwd';

function freePort() {
  return new Promise((resolvePort, reject) => {
    const probe = createServer();
    probe.once('error', reject);
    probe.listen(0, '127.0.0.1', () => {
      const { port } = probe.address();
      probe.close(() => resolvePort(port));
    });
  });
}

function listening(port) {
  return new Promise((resolveUp) => {
    const socket = createConnection({ host: '127.0.0.1', port });
    socket.once('connect', () => { socket.destroy(); resolveUp(true); });
    socket.once('error', () => resolveUp(false));
  });
}

export async function startBroker() {
  const dir = await mkdtemp(join(tmpdir(), 'armd-broker-'));
  // Started as root, mosquitto runs as its own user, which must read the files in here.
  await chmod(dir, 0o755);
  const port = await freePort();
  const passwd = join(dir, 'passwd');
  await writeFile(passwd, '');
  for (const user of USERS) {
    await promisify(execFile)(MOSQUITTO_PASSWD, ['-b', passwd, user, `${user}-secret`]);
    await writeFile(join(dir, `${user}.password`), `${user}-secret\n`);
  }
  await writeFile(join(dir, 'acl'), 'user cell\ntopic readwrite armd/#\n\nuser viewer\ntopic read armd/#\n');
  await writeFile(join(dir, 'mosquitto.conf'), [`listener ${port} 127.0.0.1`, 'allow_anonymous false',
    `password_file ${passwd}`, `acl_file ${join(dir, 'acl')}`, ''].join('\n'));
  const child = spawn(MOSQUITTO, ['-c', join(dir, 'mosquitto.conf')], { stdio: 'ignore' });
  const exited = new Promise((r) => child.once('exit', r));
  await until(`mosquitto to listen on ${port}`, () => {
    if (child.exitCode !== null) throw new Error(`mosquitto exited with ${child.exitCode}`);
    return listening(port);
  }, 10000);
  return {
    url: `mqtt://127.0.0.1:${port}`,
    passwordFile: (user) => join(dir, `${user}.password`),
    async stop() {
      if (child.exitCode === null) {
        child.kill('SIGTERM');
        await exited;
      }
      await rm(dir, { recursive: true, force: true });
    },
  };
}
