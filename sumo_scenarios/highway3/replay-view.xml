<!-- sumo-gui view settings that `ecosim replay` uses for this scenario: cars drawn as cars. -->
<viewsettings>
    <scheme name="real world"/>
</viewsettings>
