"""Test fixtures of the PROM-Net stack, kept out of the packages a robot installs: footage with known pixels
(`footage`), a box world seen by the planner's camera (`boxes`) and a copy-last model with the shipped model's
contract (`fixture_model`). The packages' tests, the integration tests and the benchmarks import them from here."""
