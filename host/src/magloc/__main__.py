import sys

from magloc.cli import main

sys.exit(main())
