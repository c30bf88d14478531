set(TEST_TARGET pbx-cfem)
deal_ii_pickup_tests()
