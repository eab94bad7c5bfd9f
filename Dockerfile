# armd in four stages: deps → build → test (the whole suite, against the simulated arm) and a
# runtime image. No Docker engine runs on the project's machines: scripts/test-container builds
# this file with buildah, from a debootstrapped bookworm imported as debian:bookworm.

FROM docker.io/library/debian:bookworm AS deps
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /src
# Only what scripts/deps reads, so that this slow layer is rebuilt when the package list changes,
# not on every edit of the source.
COPY scripts/deps scripts/packages.txt scripts/
RUN scripts/deps && rm -rf /var/lib/apt/lists/*

FROM deps AS build
# Where the npm registry sits behind a TLS-inspecting proxy, its CA must be trusted:
# scripts/test-container lends the host's bundle and names it here. Unset elsewhere.
ARG NODE_EXTRA_CA_CERTS
COPY . .
# deps again for the page's npm packages, now that web/ is here.
RUN scripts/deps && scripts/build && scripts/stage-runtime /opt/armd

FROM build AS test
RUN scripts/test

FROM docker.io/library/debian:bookworm AS runtime
COPY --from=build /opt/armd /opt/armd
# Only the shared libraries that the shipped programs load, as stage-runtime listed them.
RUN packages=$(cat /opt/armd/debian-packages.txt) \
    && if [ -n "$packages" ]; then \
        apt-get update -q \
        && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $packages \
        && rm -rf /var/lib/apt/lists/*; \
    fi
ENV PATH=/opt/armd/bin:$PATH
WORKDIR /opt/armd
EXPOSE 8080
CMD ["armd", "serve", "--sim", "--listen", "0.0.0.0:8080", "--web-root", "/opt/armd/web"]
