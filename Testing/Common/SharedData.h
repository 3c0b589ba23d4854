#ifndef QL_TEST_SHARED_DATA_H
#define QL_TEST_SHARED_DATA_H

// What a test does when the team's shared folder (QUADLAYOUT_SHARED_DIR) or a mesh in it is
// missing: skip, unless the build requires the data (QUADLAYOUT_REQUIRE_SHARED_DATA, on in CI),
// where the same message is a failure, so that a CI run without the data cannot pass.
//   if (shared.empty())
//     QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << " not found";

#include <gtest/gtest.h>

#if defined(QL_REQUIRE_SHARED_DATA) && QL_REQUIRE_SHARED_DATA
#define QL_SHARED_DATA_MISSING() GTEST_FAIL() << "(QUADLAYOUT_REQUIRE_SHARED_DATA is on) "
#else
#define QL_SHARED_DATA_MISSING() GTEST_SKIP()
#endif

#endif
