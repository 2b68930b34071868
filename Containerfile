# The testbed's container image: Debian 12 with the testbed installed from
# its Debian package (scripts/package.sh), so that it runs on any Linux host
# with podman, docker or (converted) Apptainer — a RHEL or Rocky cluster
# included. scripts/container.sh builds it; docs/container.md says how,
# with or without an image registry.
#
#   podman build --build-arg BASE=<Debian 12 image> -f Containerfile -t testbed build/package
ARG BASE=docker.io/library/debian:bookworm-slim
FROM ${BASE}
COPY testbed_*_amd64.deb /tmp/
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends /tmp/testbed_*_amd64.deb \
 && rm -rf /var/lib/apt/lists/* /tmp/testbed_*_amd64.deb \
 && testbed --version
WORKDIR /work
ENTRYPOINT ["testbed"]
CMD ["--help"]
