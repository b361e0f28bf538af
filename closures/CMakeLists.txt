# closures: Table 2 of Gu et al. (2019) as a small dependency-free C++20 library.
