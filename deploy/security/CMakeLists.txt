# Development PKIs in the build tree (docs/security.md), so the default deployment (local.yaml),
# the demo and the tests run secured from a fresh clone without a manual key step. Made by
# make_pki.sh when missing or when the deployment changes; existing keys are kept. Never
# committed (build/ is ignored). Deployments on real hosts make their own (make_pki.sh).
# Each PKI is two folders: ${TELEOP_PKI_ROOT}/NAME, the station folder the deployments point at,
# and ${TELEOP_PKI_ROOT}/NAME_ca beside it, the CA keys and revocation database (make_pki.sh's
# default CA folder), which no deployment points at.
set(make_pki ${CMAKE_CURRENT_SOURCE_DIR}/make_pki.sh)
set(TELEOP_PKI_ROOT ${CMAKE_BINARY_DIR}/pki CACHE INTERNAL "build-tree development PKIs")

# teleop_dev_pki(NAME DEPLOYMENT): ${TELEOP_PKI_ROOT}/NAME from the deployment's security section.
function(teleop_dev_pki name deployment)
  set(stamp ${TELEOP_PKI_ROOT}/${name}/identity_crl.pem)
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND ${make_pki} ${TELEOP_PKI_ROOT}/${name} --deployment ${deployment}
    DEPENDS ${deployment} ${make_pki} ${CMAKE_CURRENT_SOURCE_DIR}/pki_documents.py
    COMMENT "Development DDS Security PKI ${name} (deploy/security/make_pki.sh)"
    VERBATIM)
  add_custom_target(pki_${name} ALL DEPENDS ${stamp})
endfunction()

teleop_dev_pki(local ${PROJECT_SOURCE_DIR}/config/deployments/local.yaml)
teleop_dev_pki(netns ${PROJECT_SOURCE_DIR}/config/deployments/netns_mapper_on_master.yaml)
# bench_growth's PKI (config/deployments/bench_growth.yaml): a second slave-role identity
# (slave2) for the hostile test of a mapper that must follow only its configured slave.
teleop_dev_pki(bench_growth ${PROJECT_SOURCE_DIR}/config/deployments/bench_growth.yaml)
