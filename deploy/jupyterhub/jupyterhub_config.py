# graspviz's JupyterHub: one server per student, each landing on the tour as a Voila app.
#
# Start it with `graspviz hub` (or `bash scripts/hub`): that command checks the options,
# makes a new state folder for the run (secrets, database; mode 0700, outside the course
# and the repository) and starts `jupyterhub -f` this file with the GRASPVIZ_HUB_*
# variables below set. Defaults: http://127.0.0.1:8000/, the shared-password
# authenticator, idle servers stopped after an hour (graspviz.hub).
#
# Authentication, plainly: JupyterHub's shared-password authenticator. Every student types
# any user name and the one class password the teacher gives out; anyone who knows the
# password can log in as any (non-admin) name, including another student's. It keeps a
# classroom's servers apart from passers-by, not students from each other. Tests use the
# dummy authenticator (any name, any password), which graspviz hub allows on loopback only.
#
# Spawner: SimpleLocalProcessSpawner, local processes of the user running the hub (one
# machine, the tests). A student's server runs the lessons only (graspviz.hub's
# singleuser_args: no code over kernel websockets, read-only contents, no terminals, at
# most 3 kernels), but processes of one user are not isolated from each other. For a real
# class use Zero to JupyterHub (deploy/z2jh/config.yaml: one container per student).
#
# Memory per student: c.Spawner.mem_guarantee / mem_limit below come from measured sizes
# (graspviz.hub.MEM_GUARANTEE_GB, MEM_LIMIT_GB: one server of about 0.22 GB and kernels of
# 0.35 GB each). KubeSpawner (Zero to JupyterHub) and DockerSpawner enforce them;
# the local spawners (LocalProcessSpawner, SimpleLocalProcessSpawner) do NOT: here they
# are recorded, and the cap on kernels per student is what bounds a student's memory.
# ruff: noqa: F821  (`c`, the config object, is JupyterHub's)

import json
import os
from pathlib import Path

from graspviz import hub

env = os.environ
state = Path(env["GRASPVIZ_HUB_STATE"])  # made by graspviz hub; never in the course folder
ip = env.get("GRASPVIZ_HUB_IP", "127.0.0.1")
port = int(env.get("GRASPVIZ_HUB_PORT", hub.PORT))
cull_servers = int(env.get("GRASPVIZ_HUB_CULL_SERVERS", hub.CULL_SERVERS))
cull_idle = int(env.get("GRASPVIZ_HUB_CULL_IDLE", 600))
python = env.get("GRASPVIZ_HUB_PYTHON", "python3")

# --- the hub: public address, its API and the proxy's API on loopback, state files ----
c.JupyterHub.bind_url = f"http://{ip}:{port}/"
c.JupyterHub.hub_ip = "127.0.0.1"
c.JupyterHub.hub_port = int(env["GRASPVIZ_HUB_API_PORT"])
c.ConfigurableHTTPProxy.api_url = f"http://127.0.0.1:{env['GRASPVIZ_HUB_PROXY_API_PORT']}"
c.ConfigurableHTTPProxy.command = json.loads(env["GRASPVIZ_HUB_PROXY"])
c.ConfigurableHTTPProxy.auth_token = (state / "proxy_token").read_text().strip()
c.ConfigurableHTTPProxy.pid_file = str(state / "proxy.pid")
c.JupyterHub.cookie_secret_file = str(state / "jupyterhub_cookie_secret")  # 0600, by the hub
c.JupyterHub.db_url = f"sqlite:///{state / 'jupyterhub.sqlite'}"
c.JupyterHub.pid_file = str(state / "jupyterhub.pid")
c.JupyterHub.cleanup_servers = True  # the hub's exit stops the students' servers
c.JupyterHub.cleanup_proxy = True
c.JupyterHub.last_activity_interval = hub.activity_interval(cull_servers)

# --- who logs in -----------------------------------------------------------------------
if env.get("GRASPVIZ_HUB_AUTH", "shared-password") == "dummy":
    c.JupyterHub.authenticator_class = "dummy"  # tests: any name, any password
else:
    c.JupyterHub.authenticator_class = "shared-password"
    c.SharedPasswordAuthenticator.user_password = (state / "password").read_text().strip()
c.Authenticator.allow_all = True  # any student name (the password is what gates entry)

# --- one server per student: Jupyter Server with Voila, on the course folder -----------
c.JupyterHub.spawner_class = "simple"  # SimpleLocalProcessSpawner (see above)
c.SimpleLocalProcessSpawner.home_dir_template = str(state / "users" / "{username}")
c.Spawner.ip = "127.0.0.1"
c.Spawner.cmd = [python, "-m", "jupyterhub.singleuser"]
c.Spawner.notebook_dir = env.get("GRASPVIZ_HUB_ROOT", str(hub.LESSONS_DIR))
c.Spawner.default_url = hub.DEFAULT_URL  # the tour as an app
c.Spawner.args = hub.singleuser_args(cull_idle)
if os.getuid() == 0:  # a container or CI running as root: Jupyter Server refuses otherwise
    c.Spawner.args.append("--allow-root")
c.Spawner.environment = {
    "JUPYTER_PATH": env["GRASPVIZ_HUB_TEMPLATE"],  # the class template (no CDN)
    # this folder's jupyter_server_config.py: no MathJax from a CDN (None cannot be given
    # on the command line, and jupyterhub-singleuser ignores --config)
    "JUPYTER_CONFIG_PATH": str(hub.DEPLOY_DIR),
    "GRASPVIZ_CLASS": "1",  # Save HTML downloads to the student's browser, never a file
    "JUPYTERHUB_ACTIVITY_INTERVAL": str(hub.activity_interval(cull_servers)),
}
c.Spawner.start_timeout = 120
c.Spawner.http_timeout = 60
c.Spawner.mem_guarantee = hub.mem_text(hub.MEM_GUARANTEE_GB)  # enforced by Kube/Docker only
c.Spawner.mem_limit = hub.mem_text(hub.MEM_LIMIT_GB)  # enforced by Kube/Docker only

# --- idle servers stopped: jupyterhub-idle-culler as a hub service ---------------------
c.JupyterHub.services = [{
    "name": "idle-culler",
    "command": [python, "-m", "jupyterhub_idle_culler", f"--timeout={cull_servers}",
                f"--cull-every={hub.cull_every(cull_servers)}"],
}]
c.JupyterHub.load_roles = [{
    "name": "idle-culler",
    "scopes": ["list:users", "read:users:activity", "read:servers", "delete:servers"],
    "services": ["idle-culler"],
}]
