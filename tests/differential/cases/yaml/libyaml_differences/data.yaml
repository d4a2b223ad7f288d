a:
﻿b: 1
empty: !
