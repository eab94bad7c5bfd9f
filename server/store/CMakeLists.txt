find_package(SQLite3 REQUIRED)
find_package(nlohmann_json REQUIRED)

# db/migrations/*.sql stay the source of truth; they are compiled into the library as raw
# string literals so an installed armd needs no path to them. Editing or adding a file
# re-runs the configure step.
set(ARMD_MIGRATIONS_DIR ${PROJECT_SOURCE_DIR}/db/migrations)
file(GLOB ARMD_MIGRATION_FILES CONFIGURE_DEPENDS ${ARMD_MIGRATIONS_DIR}/*.sql)
list(SORT ARMD_MIGRATION_FILES)
set(ARMD_MIGRATION_ENTRIES "")
foreach(file IN LISTS ARMD_MIGRATION_FILES)
    get_filename_component(name ${file} NAME)
    if(NOT name MATCHES "^([0-9][0-9][0-9][0-9])_[a-z0-9_]+\\.sql$")
        message(FATAL_ERROR "migration ${name}: name it NNNN_lowercase_words.sql")
    endif()
    math(EXPR version "${CMAKE_MATCH_1}")
    file(READ ${file} sql)
    if(sql MATCHES "\\)armd_sql\"")
        message(FATAL_ERROR "migration ${name} contains the raw string delimiter )armd_sql\"")
    endif()
    string(APPEND ARMD_MIGRATION_ENTRIES
        "    {${version}, \"${name}\", R\"armd_sql(${sql})armd_sql\"},\n")
endforeach()
set(ARMD_MIGRATIONS_CPP ${CMAKE_CURRENT_BINARY_DIR}/bundled_migrations.cpp)
configure_file(bundled_migrations.cpp.in ${ARMD_MIGRATIONS_CPP} @ONLY)

add_library(armd_store
    carried.cpp
    cells.cpp
    csv.cpp
    csv_export.cpp
    database.cpp
    filter.cpp
    history_reader.cpp
    jobs.cpp
    migrations.cpp
    object_rows.cpp
    objects.cpp
    outbox.cpp
    programs.cpp
    records.cpp
    sort_modes.cpp
    sql_filter.cpp
    statistics.cpp
    store.cpp
    wal_checkpointer.cpp
    ${ARMD_MIGRATIONS_CPP})
target_link_libraries(armd_store PUBLIC armd_common Threads::Threads PRIVATE armd_log SQLite::SQLite3 nlohmann_json::nlohmann_json)
armd_warnings(armd_store)
