# expect: deployment_not_yaml.yaml:
transport: {domain_id: 42
robots: [
