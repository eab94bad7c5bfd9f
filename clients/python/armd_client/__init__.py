"""A client for armd's REST API, standard library only (docs/python-client.md).

    from armd_client import Client
    arm = Client("http://127.0.0.1:8080", token)
    with arm.control():
        job = arm.start_job(mode=2, count=10)
        arm.wait_for_job(job["id"])
"""
from .client import ArmdError, Client

__all__ = ["ArmdError", "Client"]
