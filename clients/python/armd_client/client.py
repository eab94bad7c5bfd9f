"""armd's REST API as methods, each answer typed by the OpenAPI document's own schemas (models.py).

Every request carries the token; the ones that move the arm also the control lease, taken with
take_lease() or for a block with control(). Every refusal is an ArmdError with the server's status,
code, message and, where it names them, the field at fault, the program step, or the keep-out zone
and link.
"""
from __future__ import annotations

import contextlib
import json
import pathlib
import time
import urllib.error
import urllib.parse
import urllib.request
from typing import Any, Iterator, Optional, Sequence, Union

from . import models

TERMINAL_JOB_STATES = ("completed", "stopped", "aborted", "error", "interrupted")
TERMINAL_RUN_STATES = ("completed", "stopped", "aborted", "error", "interrupted")


class ArmdError(Exception):
    """A request armd refused, or could not be reached for (status 0)."""

    def __init__(self, status: int, code: str, message: str, details: Optional[dict[str, Any]] = None):
        super().__init__(f"{status} {code}: {message}")
        self.status = status
        self.code = code
        self.message = message
        self.details = details or {}

    @property
    def field(self) -> Optional[str]:
        return self.details.get("field")

    @property
    def step(self) -> Optional[str]:
        """The program step at fault, addressed as "3.2" (docs/programs.md)."""
        return self.details.get("step")

    @property
    def zone(self) -> Optional[str]:
        return self.details.get("zone")

    @property
    def link(self) -> Optional[str]:
        return self.details.get("link")


class Client:
    def __init__(self, base_url: str, token: str, timeout_s: float = 30.0):
        self.base_url = base_url.rstrip("/")
        self.token = token
        self.timeout_s = timeout_s
        self.lease_id: Optional[str] = None

    # The HTTP underneath: JSON in and out, the token always, the lease when one is held.
    def request(self, method: str, path: str, body: Any = None, query: Optional[dict[str, Any]] = None) -> Any:
        url = self.base_url + path
        if query:
            url += "?" + urllib.parse.urlencode({k: v for k, v in query.items() if v is not None})
        headers = {"X-Api-Key": self.token, "Accept": "application/json", "Origin": self.base_url}
        if self.lease_id:
            headers["X-Lease-Id"] = self.lease_id
        data = None
        if body is not None:
            data = json.dumps(body).encode()
            headers["Content-Type"] = "application/json"
        req = urllib.request.Request(url, data=data, method=method, headers=headers)
        try:
            with urllib.request.urlopen(req, timeout=self.timeout_s) as response:
                text = response.read()
        except urllib.error.HTTPError as failure:
            raise self._refusal(failure) from None
        except (urllib.error.URLError, OSError) as failure:
            raise ArmdError(0, "unreachable", f"{url}: {failure}") from None
        return json.loads(text) if text else None

    @staticmethod
    def _refusal(failure: urllib.error.HTTPError) -> ArmdError:
        try:
            error = json.loads(failure.read())["error"]
        except (ValueError, KeyError, TypeError):
            return ArmdError(failure.code, f"http_{failure.code}", failure.reason or "no error body")
        details = {k: v for k, v in error.items() if k not in ("code", "message")}
        return ArmdError(failure.code, error.get("code", f"http_{failure.code}"), error.get("message", ""), details)

    # Reading the arm.
    def status(self) -> models.Status:
        return self.request("GET", "/api/status")

    def arm_model(self) -> models.ArmModel:
        return self.request("GET", "/api/arm/model")

    def poses(self) -> models.Poses:
        return self.request("GET", "/api/poses")

    # The control lease: one holder at a time; every request made with it renews it.
    def take_lease(self) -> str:
        grant = self.request("POST", "/api/lease")
        self.lease_id = grant["lease_id"]
        return self.lease_id

    def release_lease(self) -> None:
        if self.lease_id:
            self.request("DELETE", "/api/lease")
            self.lease_id = None

    @contextlib.contextmanager
    def control(self) -> Iterator["Client"]:
        """The lease for a block, released at its end whatever happens inside."""
        self.take_lease()
        try:
            yield self
        finally:
            self.release_lease()

    # Moving the arm (each answers once it has arrived).
    def jog(self, joint: str, step_deg: Optional[float] = None, target_deg: Optional[float] = None) -> models.Arm:
        body: dict[str, Any] = {"joint": joint}
        if step_deg is not None:
            body["step_deg"] = step_deg
        if target_deg is not None:
            body["target_deg"] = target_deg
        return self.request("POST", "/api/jog", body)

    def move_joints(self, angles_deg: Sequence[float], gripper_mm: Optional[float] = None) -> models.Arm:
        body: dict[str, Any] = {"angles_deg": list(angles_deg)}
        if gripper_mm is not None:
            body["gripper_mm"] = gripper_mm
        return self.request("POST", "/api/move/joints", body)

    def move_pose(self, x_mm: float, y_mm: float, z_mm: float, pitch_deg: float,
                  roll_deg: Optional[float] = None) -> models.Arm:
        body: dict[str, Any] = {"x_mm": x_mm, "y_mm": y_mm, "z_mm": z_mm, "pitch_deg": pitch_deg}
        if roll_deg is not None:
            body["roll_deg"] = roll_deg
        return self.request("POST", "/api/move/pose", body)

    def gripper(self, action: Optional[str] = None, opening_mm: Optional[float] = None) -> models.Arm:
        body = {"action": action} if action is not None else {"opening_mm": opening_mm}
        return self.request("POST", "/api/gripper", body)

    def emergency_stop(self) -> Any:
        return self.request("POST", "/api/estop")

    def clear_emergency_stop(self) -> Any:
        return self.request("POST", "/api/estop/reset")

    # Sort jobs.
    def start_job(self, mode: int, count: Optional[int] = None, until_empty_s: Optional[float] = None) -> models.Job:
        body: dict[str, Any] = {"mode": mode}
        if count is not None:
            body["count"] = count
        if until_empty_s is not None:
            body["until_empty_s"] = until_empty_s
        return self.request("POST", "/api/jobs", body)

    def job(self, job_id: int) -> models.Job:
        return self.request("GET", f"/api/jobs/{job_id}")

    def jobs(self, limit: int = 20, offset: int = 0) -> models.JobPage:
        return self.request("GET", "/api/jobs", query={"limit": limit, "offset": offset})

    def control_job(self, job_id: int, action: str) -> models.Job:
        """action: "pause", "resume", "stop" (after this object) or "abort"."""
        return self.request("POST", f"/api/jobs/{job_id}/{action}")

    def wait_for_job(self, job_id: int, timeout_s: float = 600.0, every_s: float = 0.25) -> models.Job:
        """Polls until the job has ended; its final state. Raises TimeoutError past timeout_s."""
        deadline = time.monotonic() + timeout_s
        while True:
            job = self.job(job_id)
            if job["status"] in TERMINAL_JOB_STATES:
                return job
            if time.monotonic() > deadline:
                raise TimeoutError(f"job {job_id} still {job['status']} after {timeout_s} s")
            time.sleep(every_s)

    # The sorted-object history; filters as docs/rest.md lists them (from, to, class, mode, job,
    # min_height_mm, max_height_mm, outcome, order, limit, offset).
    def objects(self, **filters: Any) -> models.ObjectPage:
        return self.request("GET", "/api/objects", query=_filters(filters))

    def object_stats(self, **filters: Any) -> models.ObjectStats:
        return self.request("GET", "/api/objects/stats", query=_filters(filters))

    # Keep-out zones (docs/motion.md "Keep-out zones").
    def keep_out(self) -> models.KeepOut:
        return self.request("GET", "/api/keep-out")

    def put_zone(self, name: str, min_mm: Sequence[float], max_mm: Sequence[float]) -> models.KeepOut:
        return self.request("PUT", f"/api/keep-out/zones/{urllib.parse.quote(name)}",
                            {"min_mm": list(min_mm), "max_mm": list(max_mm)})

    def remove_zone(self, name: str) -> models.KeepOut:
        return self.request("DELETE", f"/api/keep-out/zones/{urllib.parse.quote(name)}")

    # Programs (docs/programs.md): saved versioned on the server, checked, run step by step.
    def list_programs(self) -> list[models.ProgramSummary]:
        return self.request("GET", "/api/programs")["programs"]

    def get_program(self, name: str, version: Optional[int] = None) -> models.Program:
        return self.request("GET", _program_path(name), query={"version": version})

    def save_program(self, name: str, steps: Sequence[dict[str, Any]], description: str = "") -> models.Program:
        """Saves a new version (lease)."""
        return self.request("PUT", _program_path(name), {"description": description, "steps": list(steps)})

    def delete_program(self, name: str) -> None:
        self.request("DELETE", _program_path(name))

    def program_versions(self, name: str) -> list[models.ProgramSummary]:
        """Newest first."""
        return self.request("GET", _program_path(name) + "/versions")["versions"]

    def check_program(self, document: dict[str, Any]) -> models.ProgramCheck:
        """A program file's document, or a saved Program (its version and saved_at are left out).
        A failing step is in the answer's "failure", not raised; only a malformed document raises."""
        body = {key: document[key] for key in ("name", "description", "steps") if key in document}
        return self.request("POST", "/api/programs/check", body)

    def run_program(self, name: str, version: Optional[int] = None, step_mode: bool = False) -> models.ProgramRun:
        body: dict[str, Any] = {"step_mode": step_mode}
        if version is not None:
            body["version"] = version
        return self.request("POST", _program_path(name) + "/run", body)

    def current_program_run(self) -> models.ProgramRun:
        return self.request("GET", "/api/program-runs/current")

    def program_run(self, run_id: int) -> models.ProgramRun:
        return self.request("GET", f"/api/program-runs/{run_id}")

    def program_runs(self, limit: int = 20, offset: int = 0) -> models.ProgramRunPage:
        return self.request("GET", "/api/program-runs", query={"limit": limit, "offset": offset})

    def pause_program_run(self) -> models.ProgramRun:
        return self.request("POST", "/api/program-runs/current/pause")

    def resume_program_run(self) -> models.ProgramRun:
        """In step mode: runs the next step."""
        return self.request("POST", "/api/program-runs/current/resume")

    def stop_program_run(self) -> models.ProgramRun:
        """Stops after the current step."""
        return self.request("POST", "/api/program-runs/current/stop")

    def abort_program_run(self) -> models.ProgramRun:
        """Holds the arm now."""
        return self.request("POST", "/api/program-runs/current/abort")

    def wait_for_program_run(self, run_id: Optional[int] = None, timeout_s: float = 600.0,
                             every_s: float = 0.25) -> models.ProgramRun:
        """Polls the run (the current one without run_id) until it has ended; its final state.
        Raises TimeoutError past timeout_s."""
        deadline = time.monotonic() + timeout_s
        while True:
            run = self.program_run(run_id) if run_id is not None else self.current_program_run()
            if run["state"] in TERMINAL_RUN_STATES:
                return run
            if time.monotonic() > deadline:
                raise TimeoutError(f"program run {run['id']} still {run['state']} after {timeout_s} s")
            time.sleep(every_s)

    def import_program_file(self, path: Union[str, pathlib.Path]) -> models.Program:
        """Saves the program a file holds under the file's own "name" (lease)."""
        document = json.loads(pathlib.Path(path).read_text())
        return self.request("PUT", _program_path(document["name"]), document)

    def export_program_file(self, name: str, path: Union[str, pathlib.Path],
                            version: Optional[int] = None) -> models.Program:
        """Writes the program (its latest version without one) in the file format: name, description, steps."""
        program = self.get_program(name, version)
        document = {"name": program["name"], "description": program["description"], "steps": program["steps"]}
        pathlib.Path(path).write_text(json.dumps(document, indent=2) + "\n")
        return program


def _program_path(name: str) -> str:
    return "/api/programs/" + urllib.parse.quote(name, safe="")


def _filters(filters: dict[str, Any]) -> dict[str, Any]:
    # "class" is a Python keyword: class_ stands for it.
    return {("class" if key == "class_" else key): value for key, value in filters.items()}
