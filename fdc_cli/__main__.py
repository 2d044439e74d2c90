from fdc_cli.cli.main import main

main()
