# The students' image for Zero to JupyterHub (KubeSpawner): the suite's pinned environment.
# Build from the repository root:
#   docker build -f class/z2jh/Dockerfile -t REGISTRY/vibelib-class:TAG .
# then set singleuser.image.name/tag in class/z2jh/values.yaml.
FROM python:3.11-slim-bookworm

# The chart runs the server as uid 1000 (singleuser.uid), home /home/jovyan (a volume).
RUN useradd --create-home --uid 1000 --user-group --shell /bin/bash jovyan

# The same pinned environment as ./suite (environment.txt, whose last line installs vibelib
# itself, editable, from /srv/vibelib), but for one package: jupyterhub-singleuser must have the
# hub's version, and the chart's hub is JupyterHub 5.5.0 (the chart's appVersion, recorded in
# documented-keys.txt), where ./suite hub pins 6.1.1. A hub warns of a major.minor mismatch,
# which can fail logins with redirect loops. tests/test_class_config.py keeps the two equal.
ARG JUPYTERHUB_VERSION=5.5.0
WORKDIR /srv/vibelib
COPY environment.txt pyproject.toml README.md ./
COPY vibelib ./vibelib
RUN python -m pip install --no-cache-dir -r environment.txt \
    && python -m pip install --no-cache-dir "jupyterhub==${JUPYTERHUB_VERSION}" \
    && python -m pip check

# The notebooks every student gets a copy of (copied into the home at the server's first start
# by the chart's lifecycle hook, see values.yaml), JupyterLab without the news question, and a
# server that gzips what it sends (as ./suite sets up its own).
COPY notebooks ./notebooks
COPY class/lab-overrides.json /usr/local/share/jupyter/lab/settings/overrides.json
COPY class/jupyter_server_config.json /usr/local/etc/jupyter/jupyter_server_config.json

USER 1000
WORKDIR /home/jovyan
ENV SHELL=/bin/bash
EXPOSE 8888
CMD ["jupyterhub-singleuser"]
