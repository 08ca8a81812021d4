# Shortcuts. The test command of record is ./scripts/test.sh (README).
.PHONY: test demo report fuzz fuzz-long

test:
	./scripts/test.sh

demo:
	cargo run --release -p messypile-cli -- demo

report:
	cargo run --release -p messypile-cli -- report

# A short fuzzing session: 60 s per target (nightly + cargo-fuzz, installed
# on demand). Crashes land in fuzz/artifacts/<target>/.
FUZZ_SECONDS ?= 60
fuzz:
	./scripts/fuzz.sh $(FUZZ_SECONDS)

fuzz-long:
	./scripts/fuzz.sh 600
