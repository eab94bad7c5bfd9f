# armd in four stages: deps → build → test (the whole suite, against the simulated arm) and a
# runtime image. No Docker engine runs on the project's machines: scripts/test-container builds
# this file with buildah, from a debootstrapped bookworm imported as debian:bookworm.

FROM docker.io/library/debian:bookworm AS deps
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /src
# Only what scripts/deps reads, so that this slow layer is rebuilt when the package list changes,
# not on every edit of the source.
COPY scripts/deps scripts/packages.txt scripts/
# No service starts inside an image build (mosquitto's and prometheus's packages would try):
# the tests start their own broker.
RUN printf '#!/bin/sh\nexit 101\n' >/usr/sbin/policy-rc.d && chmod 755 /usr/sbin/policy-rc.d \
    && scripts/deps && rm -rf /var/lib/apt/lists/*

FROM deps AS build
# Where the npm registry sits behind a TLS-inspecting proxy, its CA must be trusted:
# scripts/test-container lends the host's bundle and names it here. Unset elsewhere.
ARG NODE_EXTRA_CA_CERTS
COPY . .
# deps again for the page's npm packages, now that web/ is here.
RUN scripts/deps && scripts/build && scripts/stage-runtime /opt/armd

FROM build AS test
# The suite against the simulated arm; the fuzzers' clang build is the host's CI phase, not
# repeated here, which keeps the two runs together inside CI's hour.
RUN ARMD_TEST_FUZZ=0 scripts/test

FROM docker.io/library/debian:bookworm AS runtime
COPY --from=build /opt/armd /opt/armd
# Only the shared libraries that the shipped programs load, as stage-runtime listed them.
RUN packages=$(cat /opt/armd/debian-packages.txt) \
    && if [ -n "$packages" ]; then \
        apt-get update -q \
        && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $packages \
        && rm -rf /var/lib/apt/lists/*; \
    fi
# armd runs unprivileged. dialout is the group that owns serial ports on Debian (/dev/ttyUSB*,
# /dev/ttyACM*); its number, 20, is the same on the Debian or Ubuntu host that lends the port.
RUN useradd --system --uid 10001 --user-group --groups dialout --home-dir /var/lib/armd \
        --no-create-home --shell /usr/sbin/nologin armd \
    && install -d -o armd -g armd -m 0700 /var/lib/armd
COPY scripts/container-entrypoint /opt/armd/bin/armd-entrypoint
COPY scripts/container-health /opt/armd/bin/armd-health
# The history, its token and the arm's config (which teaching and calibration rewrite) live in
# the volume, so they outlive the container; the shipped config seeds it on the first start.
ENV PATH=/opt/armd/bin:$PATH XDG_STATE_HOME=/var/lib
VOLUME /var/lib/armd
USER armd
WORKDIR /var/lib/armd
EXPOSE 8080
HEALTHCHECK --interval=30s --timeout=5s --start-period=20s --retries=3 CMD ["armd-health"]
ENTRYPOINT ["armd-entrypoint"]
CMD ["armd", "serve", "--sim", "--listen", "0.0.0.0:8080", "--web-root", "/opt/armd/web", "--config", "/var/lib/armd/al5d.json"]
