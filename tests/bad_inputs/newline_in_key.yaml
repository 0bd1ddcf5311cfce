"a\nb": 1
