# Prints the MQTT delivery figures of issue 18 against a real mosquitto it starts itself: commit to
# subscriber latency, the drain after a broker outage, many cells at once, and what it costs.
add_executable(bench_mqtt_delivery mqtt_delivery_bench.cpp)
target_link_libraries(bench_mqtt_delivery PRIVATE armd_mqtt armd_test_broker)
armd_warnings(bench_mqtt_delivery)
