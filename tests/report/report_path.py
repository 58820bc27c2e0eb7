# SPDX-License-Identifier: Apache-2.0
"""Puts bench/report (the report's modules) on the import path of the tests beside this file."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench",
                                "report"))
