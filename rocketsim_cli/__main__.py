from rocketsim_cli.cli.app import main

main()
