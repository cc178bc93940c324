"""The classroom's login for real: the hub with the shared-password authenticator lets in
any name with the class password and nobody without it (issue 27)."""

from __future__ import annotations

import pytest
from hubharness import HubProcess

PASSWORD = "a class password"


def test_shared_password_lets_in_any_name_with_the_password_only(tmp_path):
    h = HubProcess(tmp_path, auth="shared-password", password=PASSWORD).start()
    try:
        for name, password in [("ada", "wrong password"), ("ada", ""), ("ben", PASSWORD[:-1]),
                               ("ben", PASSWORD.upper())]:
            with pytest.raises(PermissionError):
                h.login(name, password)
        for name in ("ada", "ben"):
            h.login(name, PASSWORD)
            me = h.api(name, "GET", "/user")
            assert me.status_code == 200 and me.json()["name"] == name
            assert me.json()["admin"] is False
        assert h.api("ada", "GET", "/users/ben").status_code in (403, 404)
    finally:
        status = h.stop()
    assert status == 0
    assert h.left == {}
