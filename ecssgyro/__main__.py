"""`python -m ecssgyro`: the same command as `ecssgyro`."""

import sys

from ecssgyro.cli.app import main

sys.exit(main())
