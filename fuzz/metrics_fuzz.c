/*
 * libFuzzer harness for metrics' input handling: the input is the stream
 * given as the operand (metrics FILE), gapref or trainsim kind.
 * tool: metrics
 */
#include "tool_harness.h"

int metrics_main(int argc, char **argv);

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *argv[] = { "metrics", fuzz_path, NULL };
	int st;

	fuzz_input(data, size, 0);
	st = fuzz_run(metrics_main, argv);
	CHECK(st != 2);
	if (st == 1)
		CHECK(strstr(fuzz_msg, fuzz_path) != NULL);
	return 0;
}
