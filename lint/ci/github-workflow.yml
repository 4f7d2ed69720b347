# Example GitHub Actions workflow for a repository of MGF scenes (copy it to
# .github/workflows/mgflint.yml). It assumes this project is vendored as a git submodule at
# tools/mgf-tools and the scenes are under scenes/; adjust both paths. Three ways to see the
# findings are shown; keep the one you like:
#   1. the gcc format and the problem matcher (annotations from the log),
#   2. the github format (annotations written as workflow commands, including notes),
#   3. SARIF uploaded to code scanning (findings in the Security tab and on pull requests).
name: mgflint
on:
  push:
  pull_request:
permissions:
  contents: read
  security-events: write  # only for the SARIF upload
jobs:
  mgflint:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
        with:
          submodules: true
      - name: Build mgflint
        run: |
          sudo apt-get update
          sudo apt-get install -y --no-install-recommends cmake g++ nlohmann-json3-dev libfmt-dev
          cmake -S tools/mgf-tools -B build -DCMAKE_BUILD_TYPE=Release -DMGF_BUILD_TESTS=OFF -DMGF_BUILD_BENCH=OFF
          cmake --build build --target mgflint -j 2
          echo "$PWD/build/lint" >> "$GITHUB_PATH"
      # 1. Annotations through the problem matcher (errors and warnings).
      - name: mgflint (problem matcher)
        run: |
          echo "::add-matcher::tools/mgf-tools/lint/ci/mgflint-problem-matcher.json"
          mgflint --format=gcc --max-warnings=0 scenes
      # 2. Annotations written by mgflint itself.
      - name: mgflint (annotations)
        if: always()
        run: mgflint --format=github --statistics scenes
      # 3. Code scanning.
      - name: mgflint (SARIF)
        if: always()
        run: mgflint --format=sarif --output-file=mgflint.sarif scenes || true
      - uses: github/codeql-action/upload-sarif@v3
        if: always()
        with:
          sarif_file: mgflint.sarif
          category: mgflint
