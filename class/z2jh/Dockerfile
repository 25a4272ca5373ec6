# The students' image for Zero to JupyterHub (KubeSpawner): the suite's pinned environment.
# Build from the repository root:
#   docker build -f class/z2jh/Dockerfile -t REGISTRY/vibelib-class:TAG .
# then set singleuser.image.name/tag in class/z2jh/values.yaml.
FROM python:3.11-slim-bookworm

# The chart runs the server as uid 1000 (singleuser.uid), home /home/jovyan (a volume).
RUN useradd --create-home --uid 1000 --user-group --shell /bin/bash jovyan

# The same pinned environment as ./suite (environment.txt, whose last line installs vibelib
# itself, editable, from /srv/vibelib).
WORKDIR /srv/vibelib
COPY environment.txt pyproject.toml README.md ./
COPY vibelib ./vibelib
RUN python -m pip install --no-cache-dir -r environment.txt \
    && python -m pip check

# The notebooks every student gets a copy of (copied into the home at the server's first start
# by the chart's lifecycle hook, see values.yaml), and JupyterLab without the news question.
COPY notebooks ./notebooks
COPY class/lab-overrides.json /usr/local/share/jupyter/lab/settings/overrides.json

USER 1000
WORKDIR /home/jovyan
ENV SHELL=/bin/bash
EXPOSE 8888
CMD ["jupyterhub-singleuser"]
