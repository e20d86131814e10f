"""``python -m bindercontact.cli``: the ``bindercontact`` command."""

import sys

from bindercontact.cli.parser import main

sys.exit(main())
