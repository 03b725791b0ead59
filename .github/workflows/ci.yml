# The repository's own CI: `.ci/run` (./workbook test on the fresh checkout) in a bare Debian 12,
# as root, so that ./workbook's bootstrap installs the Debian packages itself with apt-get
# (tools/packages/). The students' workflow is classroom.yml beside this one (written by
# `./workbook classroom`); this file is not part of the handout.
name: CI
on:
  push:
  pull_request:
permissions:
  contents: read
jobs:
  test:
    runs-on: ubuntu-latest
    container:
      image: debian:12
      options: --user root
    timeout-minutes: 120
    steps:
      - name: Install git (actions/checkout needs it for a real clone)
        run: apt-get update && apt-get install -y --no-install-recommends git ca-certificates
      - name: Checkout
        uses: actions/checkout@v4
      - name: Trust the checkout (it is owned by another user than the container's root)
        run: git config --global --add safe.directory "$GITHUB_WORKSPACE"
      - name: ./workbook test
        run: bash .ci/run
