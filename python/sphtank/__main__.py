"""python -m sphtank: the sphtank command line."""
import sys

from .cli import main

sys.exit(main())
