<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- ParaView's unstructured-grid volume representation with Piecewise's
         mappers and integrators; see vtkPiecewiseVolumeRepresentation. -->
    <RepresentationProxy name="PiecewiseVolumeRepresentation"
                         class="vtkPiecewiseVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="UnstructuredGridVolumeRepresentation">
      <Documentation>Volume rendering of unstructured grids by Piecewise: projected
      tetrahedra or exact ray casting, integrated by Piecewise's integrators.</Documentation>
      <StringVectorProperty name="PiecewiseMode"
                            command="SetPiecewiseMode"
                            number_of_elements="1"
                            default_values="Projected tetrahedra">
        <StringListDomain name="list">
          <String value="Projected tetrahedra" />
          <String value="Ray cast" />
        </StringListDomain>
        <Documentation>Projected tetrahedra (OpenGL, one fragment per cell and
        slab) or ray casting (VTK's ray-cast mapper with Piecewise's exact,
        watertight traversal).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="PiecewiseIntegrator"
                            command="SetPiecewiseIntegrator"
                            number_of_elements="1"
                            default_values="Adaptive">
        <StringListDomain name="list">
          <String value="Adaptive" />
          <String value="Linear" />
          <String value="Partial pre-integration" />
          <String value="Pre-integration" />
          <String value="Homogeneous" />
          <String value="Quadrature" />
          <String value="Reference" />
        </StringListDomain>
        <Documentation>The integrator of each ray segment. Adaptive keeps every
        pixel within PiecewiseTolerance of the exact integral; Linear is the
        exact closed form; the others are documented in Piecewise's
        Documentation/integrators.md.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="PiecewiseTolerance"
                            command="SetPiecewiseTolerance"
                            number_of_elements="1"
                            default_values="0.0009765625">
        <DoubleRangeDomain name="range" min="1e-9" max="1" />
        <Documentation>Largest pixel error allowed, in premultiplied colour
        units (default 1/1024): the Adaptive integrator's tolerance, of which
        the projected tetrahedra's slabs may use half.</Documentation>
      </DoubleVectorProperty>
    </RepresentationProxy>

    <Extension name="UnstructuredGridRepresentation">
      <Documentation>Adds the "Piecewise Volume" representation type.</Documentation>
      <RepresentationType subproxy="PiecewiseVolumeRepresentation"
                          text="Piecewise Volume" />
      <SubProxy>
        <Proxy name="PiecewiseVolumeRepresentation"
               proxygroup="representations"
               proxyname="PiecewiseVolumeRepresentation" />
        <!-- Colour and opacity maps, arrays, unit distance: those of the
             Volume representation. -->
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="SelectMapper" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Piecewise Volume">
            <Property name="PiecewiseMode" />
            <Property name="PiecewiseIntegrator" />
            <Property name="PiecewiseTolerance" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="Piecewise Volume" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <Extension name="StructuredGridRepresentation">
      <Documentation>The same type for structured grids (split into tetrahedra).</Documentation>
      <RepresentationType subproxy="PiecewiseVolumeRepresentation"
                          text="Piecewise Volume" />
      <SubProxy>
        <Proxy name="PiecewiseVolumeRepresentation"
               proxygroup="representations"
               proxyname="PiecewiseVolumeRepresentation" />
        <!-- Colour and opacity maps, arrays, unit distance: those of the
             Volume representation. -->
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="SelectMapper" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Piecewise Volume">
            <Property name="PiecewiseMode" />
            <Property name="PiecewiseIntegrator" />
            <Property name="PiecewiseTolerance" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="Piecewise Volume" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
