/*
 * libFuzzer harness for d0calc's input handling: the input is the CSV of
 * parameter sets given as the operand (d0calc FILE).
 * tool: d0calc
 */
#include "tool_harness.h"

int d0calc_main(int argc, char **argv);

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *argv[] = { "d0calc", fuzz_path, NULL };
	int st;

	fuzz_input(data, size, 0);
	st = fuzz_run(d0calc_main, argv);
	/* Bad data is status 1, and the message names the file. */
	CHECK(st != 2);
	if (st == 1)
		CHECK(strstr(fuzz_msg, fuzz_path) != NULL);
	return 0;
}
