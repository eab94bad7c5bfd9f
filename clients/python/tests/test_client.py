"""The client against a real `armd serve --sim`, as a user's script would use it: the models up to
date with the server's document, a move, a keep-out refusal read from the error, a sort job run
from a script and its objects read back from the history, the lease's rules, a program saved,
checked, run, exported and imported, and a program's check failing on a keep-out zone.

ARMD_BIN names the armd program; the server gets its own directory, port, config copy and
database, and is stopped at the end.
"""
import os
import pathlib
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import unittest
import urllib.request

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

import generate_models  # noqa: E402
from armd_client import ArmdError, Client  # noqa: E402
from armd_client.client import TERMINAL_RUN_STATES  # noqa: E402

REPO = HERE.parents[2]


def free_port():
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


class ArmdServer:
    def __init__(self):
        self.dir = pathlib.Path(tempfile.mkdtemp(prefix="armd-python-"))
        shutil.copy(REPO / "config" / "al5d.json", self.dir / "al5d.json")
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        db = self.dir / "armd.db"
        self.process = subprocess.Popen(
            [os.environ["ARMD_BIN"], "serve", "--sim", "--time-factor", "4", "--listen", f"127.0.0.1:{self.port}",
             "--db", str(db), "--config", str(self.dir / "al5d.json")],
            cwd=self.dir, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.token = self._wait_for_token(db.with_name("armd.db.token"))

    def _wait_for_token(self, token_file):
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"armd exited with {self.process.returncode}")
            try:
                with urllib.request.urlopen(self.url + "/api/health", timeout=2):
                    if token_file.exists():
                        return token_file.read_text().strip()
            except OSError:
                pass
            time.sleep(0.1)
        raise RuntimeError("armd did not answer within 60 s")

    def stop(self):
        self.process.terminate()
        self.process.wait(timeout=30)
        shutil.rmtree(self.dir, ignore_errors=True)


class ClientAgainstTheSimulatedArm(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = ArmdServer()
        cls.arm = Client(cls.server.url, cls.server.token)
        deadline = time.monotonic() + 60
        while cls.arm.status()["link"]["state"] != "ready":
            if time.monotonic() > deadline:
                raise RuntimeError("the simulated board's link never came up")
            time.sleep(0.1)

    @classmethod
    def tearDownClass(cls):
        cls.server.stop()

    def test_the_models_are_those_of_the_servers_document(self):
        document = generate_models.load(self.server.url + "/api/openapi.json")
        committed = (HERE.parent / "armd_client" / "models.py").read_text()
        self.assertEqual(generate_models.models_text(document), committed,
                         "models.py is out of date: run generate_models.py against this armd")

    def test_moving_needs_the_lease_and_a_move_answers_where_the_arm_is(self):
        with self.assertRaises(ArmdError) as refused:
            self.arm.move_joints([0, 90, -90, 0, 0])
        self.assertEqual(refused.exception.code, "lease_required")
        with self.arm.control():
            arrived = self.arm.move_joints([10, 90, -90, 0, 0], gripper_mm=20)
            self.assertAlmostEqual(arrived["joints"][0]["angle_deg"], 10, delta=0.3)
            self.assertAlmostEqual(arrived["gripper"]["opening_mm"], 20, delta=0.5)
            with self.assertRaises(ArmdError) as unreachable:
                self.arm.move_pose(900, 0, 100, 0)
            self.assertEqual((unreachable.exception.status, unreachable.exception.code), (422, "out_of_reach"))
        self.assertIsNone(self.arm.lease_id)

    def test_a_keep_out_refusal_names_its_zone_and_link(self):
        with self.arm.control():
            self.arm.move_pose(200, 0, 120, -90)
            self.arm.put_zone("shelf", [150, -60, 30], [260, 60, 50])
            try:
                with self.assertRaises(ArmdError) as refused:
                    self.arm.move_pose(200, 0, 70, -90)
                self.assertEqual(refused.exception.code, "keep_out")
                self.assertEqual((refused.exception.zone, refused.exception.link), ("shelf", "hand"))
                self.assertEqual([zone["name"] for zone in self.arm.keep_out()["zones"]], ["shelf"])
            finally:
                self.arm.remove_zone("shelf")
            self.assertEqual(self.arm.keep_out()["zones"], [])

    def test_a_script_runs_a_sort_job_and_reads_its_objects_back(self):
        with self.arm.control():
            job = self.arm.start_job(mode=2, count=3)
            with self.assertRaises(ArmdError) as busy:
                self.arm.start_job(mode=1, count=1)
            self.assertEqual((busy.exception.status, busy.exception.code), (409, "job_running"))
            done = self.arm.wait_for_job(job["id"], timeout_s=300)
        self.assertEqual(done["status"], "completed", done)
        page = self.arm.objects(job=job["id"], order="asc")
        self.assertEqual(page["total"], 3)
        for row in page["rows"]:
            self.assertIn(row["destination"], ("bucket_left", "bucket_right"))
            self.assertGreater(row["height_mm"], 0)
        stats = self.arm.object_stats(job=job["id"])
        self.assertEqual(stats["counts"]["total"], 3)
        with self.assertRaises(ArmdError) as bad:
            self.arm.objects(min_height_mm="tall")
        self.assertEqual((bad.exception.status, bad.exception.field), (400, "min_height_mm"))

    def test_a_script_saves_checks_and_runs_a_program(self):
        steps = [
            {"move_joints": {"angles_deg": [0, 60, -60, -45, 0], "gripper_mm": 30}, "label": "over the area"},
            {"gripper": {"action": "close"}},
            {"wait": {"duration_s": 0.3}},
            {"move_joints": {"angles_deg": [10, 90, -90, 0, 0]}},
        ]
        with self.arm.control():
            # Every servo commanded first: a servo's first move is one jump to its target, timed as none.
            self.arm.move_joints([0, 90, -90, 0, 0], gripper_mm=30)
            saved = self.arm.save_program("script-demo", steps, description="from a script")
            check = self.arm.check_program(saved)
            self.assertTrue(check["ok"], check["failure"])
            self.assertEqual([step["step"] for step in check["steps"]], ["1", "2", "3", "4"])
            for step in check["steps"]:
                self.assertGreater(step["duration_s"], 0, step)
            run = self.arm.run_program("script-demo")
            done = self.arm.wait_for_program_run(run["id"], timeout_s=120)
            self.assertEqual((done["state"], done["steps_done"]), ("completed", 4), done)
            self.assertEqual([step["outcome"] for step in self.arm.program_run(run["id"])["steps"]], ["done"] * 4)
            with tempfile.TemporaryDirectory() as kept:
                exported = pathlib.Path(kept) / "script-demo.json"
                self.arm.export_program_file("script-demo", exported)
                again = self.arm.import_program_file(exported)
        self.assertEqual(again["version"], saved["version"] + 1)
        self.assertEqual(again["steps"], saved["steps"])
        self.assertIn(run["id"], [listed["id"] for listed in self.arm.program_runs()["runs"]])
        self.assertEqual([v["version"] for v in self.arm.program_versions("script-demo")][:2],
                         [again["version"], saved["version"]])

    def test_a_program_in_step_mode_runs_one_step_per_resume(self):
        with self.arm.control():
            self.arm.save_program("stepwise", [{"wait": {"duration_s": 0.2}}, {"wait": {"duration_s": 0.2}}])
            run = self.arm.run_program("stepwise", step_mode=True)
            resumed = 0
            deadline = time.monotonic() + 60
            while run["state"] not in TERMINAL_RUN_STATES:
                self.assertLess(time.monotonic(), deadline, run)
                if run["state"] == "paused":
                    self.assertEqual(run["steps_done"], resumed)
                    run = self.arm.resume_program_run()
                    resumed += 1
                else:
                    time.sleep(0.05)
                    run = self.arm.current_program_run()
            done = self.arm.wait_for_program_run()
        self.assertEqual((done["id"], done["state"], done["steps_done"], resumed), (run["id"], "completed", 2, 2))

    def test_a_program_into_a_keep_out_zone_fails_its_check_naming_the_step(self):
        steps = [{"move_pose": {"x_mm": 200, "y_mm": 0, "z_mm": 120, "pitch_deg": -90}},
                 {"move_pose": {"x_mm": 200, "y_mm": 0, "z_mm": 70, "pitch_deg": -90}, "label": "down"}]
        with self.arm.control():
            self.arm.move_pose(200, 0, 120, -90)
            self.arm.save_program("into-the-shelf", steps)
            self.arm.put_zone("shelf", [150, -60, 30], [260, 60, 50])
            try:
                check = self.arm.check_program({"steps": steps})
                with self.assertRaises(ArmdError) as refused:
                    self.arm.run_program("into-the-shelf")
            finally:
                self.arm.remove_zone("shelf")
        self.assertFalse(check["ok"])
        self.assertEqual((check["failure"]["step"], check["failure"]["code"], check["failure"]["zone"]),
                         ("2", "keep_out", "shelf"))
        self.assertEqual(check["steps"][-1]["step"], "2")
        self.assertEqual((refused.exception.status, refused.exception.code, refused.exception.step),
                         (422, "keep_out", "2"))


if __name__ == "__main__":
    unittest.main()
