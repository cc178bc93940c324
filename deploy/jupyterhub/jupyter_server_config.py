# A student's single-user server under graspviz hub (jupyterhub-singleuser finds this file
# on JUPYTER_CONFIG_PATH; graspviz.hub.singleuser_args gives the rest on the command line).
# ruff: noqa: F821  (`c`, the config object, is Jupyter Server's)

# Voila's pages load MathJax from a CDN unless told otherwise; the standalone Voila of
# `graspviz class` loads none (its mathjax_url is None), and so does a student's server:
# nothing is fetched from outside (Voila's page falls back to the CDN unless both are None).
c.ServerApp.tornado_settings = {"mathjax_url": None, "mathjax_config": None}
