# graspviz on Zero to JupyterHub (the `jupyterhub` Helm chart on Kubernetes): one
# container per student, each landing on the tour as a Voila app.
#
# 1. The image: this repository's binder/ folder is a repo2docker environment. Build and
#    push it (repo2docker's base environment brings jupyterhub-singleuser):
#        repo2docker --no-run --user-id 1000 --user-name jovyan \
#            --image-name registry.example.org/graspviz:2026-12 .
#        docker push registry.example.org/graspviz:2026-12
#    (or let a BinderHub build the repository), and put its name and tag below.
# 2. Install, with the class password given on the command line, never in this file:
#        helm upgrade --install graspviz jupyterhub --repo https://hub.jupyter.org/helm-chart/ \
#            --namespace graspviz --create-namespace -f deploy/z2jh/config.yaml \
#            --set-string hub.config.SharedPasswordAuthenticator.user_password="$PASSWORD"
#
# tests/hub/test_z2jh.py validates this file (merged with the chart's defaults, as Helm
# does) against the chart's schema, deploy/z2jh/values.schema.json, and checks that the
# numbers below are graspviz.hub's.
#
# Authentication, plainly: JupyterHub's shared-password authenticator. A student types any
# user name and the class password; anyone with the password can log in under any
# non-admin name, another student's included. It keeps passers-by out, not students apart.
#
# Memory per student (graspviz.hub.MEM_GUARANTEE_GB, MEM_LIMIT_GB): a single-user server
# of about 0.22 GB and lesson kernels of 0.35 GB each; guaranteed: the server and one
# kernel; limit: the server and 3 kernels (a student's server starts at most 3). Here
# KubeSpawner enforces both (a Kubernetes request and limit); DockerSpawner would too; the
# local spawners of deploy/jupyterhub do not.
#
# Differences from `graspviz hub` on one machine: Voila's stock template (its pages load
# Font Awesome and MathJax from CDNs; the image has no graspviz-class template), and the
# students' servers are containers, isolated from each other and from the hub.

hub:
  config:
    JupyterHub:
      authenticator_class: shared-password
    Authenticator:
      allow_all: true
    KubeSpawner:
      # a student's server runs the lessons only, and culls a closed page's kernel after
      # 600 s idle, as graspviz class does (graspviz.hub.singleuser_args)
      args:
        - --VoilaConfiguration.file_allowlist=[]
        - --ServerApp.jpserver_extensions=jupyterlab=False
        - --ServerApp.jpserver_extensions=notebook=False
        - --ServerApp.jpserver_extensions=notebook_shim=False
        - --ServerApp.jpserver_extensions=jupyter_server_terminals=False
        - --ServerApp.jpserver_extensions=jupyter_lsp=False
        - --ServerApp.jpserver_extensions=jupyterlab_jupytext=False
        - --ServerApp.jpserver_extensions=voila.server_extension=True
        - --ServerApp.terminals_enabled=False
        - --ServerApp.contents_manager_class=graspviz.hub_contents.ReadOnlyContents
        - '--MappingKernelManager.allowed_message_types=["comm_open", "comm_close", "comm_msg", "comm_info_request", "kernel_info_request", "shutdown_request"]'
        - --ServerApp.kernel_manager_class=graspviz.classroom_kernels.ClassKernelManager
        - --ClassKernelManager.max_kernels=3
        - --MappingKernelManager.cull_idle_timeout=600
        - --MappingKernelManager.cull_interval=60
        - --MappingKernelManager.cull_connected=False

singleuser:
  image:
    name: registry.example.org/graspviz
    tag: "2026-12"
  # repo2docker puts the repository in the home folder: the lessons are in notebooks/
  defaultUrl: /voila/render/notebooks/00_tour.ipynb
  memory:
    guarantee: 600M
    limit: 1300M
  extraEnv:
    GRASPVIZ_CLASS: "1"  # Save HTML downloads to the student's browser, never a file
  storage:
    type: none  # the course is read only: nothing of a student's to keep

# the image is pulled onto every node before students arrive (on install and upgrade, and
# onto nodes added later), so that a first login does not wait for a 2 GB download
prePuller:
  hook:
    enabled: true
  continuous:
    enabled: true

# jupyterhub-idle-culler: a server idle for an hour is stopped (checked every 5 minutes)
cull:
  enabled: true
  timeout: 3600
  every: 300
