"""armd's REST API as methods, each answer typed by the OpenAPI document's own schemas (models.py).

Every request carries the token; the ones that move the arm also the control lease, taken with
take_lease() or for a block with control(). Every refusal is an ArmdError with the server's status,
code, message and, where it names them, the field at fault or the keep-out zone and link.
"""
from __future__ import annotations

import contextlib
import json
import time
import urllib.error
import urllib.parse
import urllib.request
from typing import Any, Iterator, Optional, Sequence

from . import models

TERMINAL_JOB_STATES = ("completed", "stopped", "aborted", "error", "interrupted")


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


def _filters(filters: dict[str, Any]) -> dict[str, Any]:
    # "class" is a Python keyword: class_ stands for it.
    return {("class" if key == "class_" else key): value for key, value in filters.items()}
